add_subdirectory(tactus)
add_subdirectory(tactusd)
add_subdirectory(tactus-galil-sim)
add_subdirectory(python)
