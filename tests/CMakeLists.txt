add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(e2e)
