# A full disk: mounts a 64 KiB tmpfs (needs root; otherwise the test is skipped, exit 77),
# runs a scene with plots into it, and checks that the run fails (exit 1) naming the
# full device, and leaves nothing behind: no output directory, no staging directory.
#   cmake -DCLI=<testbed> -DSCENE=<yaml> -DWORKDIR=<dir> -P check_full_disk.cmake
cmake_minimum_required(VERSION 3.25)
set(mnt "${WORKDIR}/tmpfs")
execute_process(COMMAND umount "${mnt}" OUTPUT_QUIET ERROR_QUIET)
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${mnt}")
execute_process(COMMAND mount -t tmpfs -o size=64k tmpfs "${mnt}" RESULT_VARIABLE mounted
                OUTPUT_QUIET ERROR_QUIET)
if(NOT mounted EQUAL 0)
  message(STATUS "cannot mount a tmpfs here (not root?): skipped")
  cmake_language(EXIT 77)
endif()
execute_process(COMMAND "${CLI}" run -q "${SCENE}" --out "${mnt}/run"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB left LIST_DIRECTORIES true "${mnt}/*" "${mnt}/.*")
execute_process(COMMAND umount "${mnt}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a run onto a full disk exited ${rc}, not 1:\n${out}${err}")
endif()
if(NOT err MATCHES "No space left on device")
  message(FATAL_ERROR "the error does not name the full disk:\n${err}")
endif()
if(NOT err MATCHES "'${mnt}/run/")
  message(FATAL_ERROR "the error names the staging path, not the output directory:\n${err}")
endif()
if(left)
  message(FATAL_ERROR "a failed run left ${left}")
endif()
message(STATUS "full disk: exit 1, '${err}', nothing left")
