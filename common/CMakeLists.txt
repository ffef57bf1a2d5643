# Small pieces every layer above may use: whole-or-nothing files, reading a whole file, directory
# locks, the names of output directories' hidden siblings, child processes
# started without a shell, counts with their nouns, shared libraries (plug-ins) and the
# SHA-256 of a file (OpenSSL).
testbed_add_library(common atomic_file.cpp directory_lock.cpp file_sha256.cpp file_text.cpp output_names.cpp plural.cpp
  shared_library.cpp subprocess.cpp)
target_link_libraries(testbed_common PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS})
