# Small pieces every layer above may use: whole-or-nothing files, reading a whole file, directory
# locks, the names of output directories' hidden siblings, child processes
# started without a shell, counts with their nouns.
testbed_add_library(common atomic_file.cpp directory_lock.cpp file_text.cpp output_names.cpp plural.cpp subprocess.cpp)
