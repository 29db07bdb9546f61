add_subdirectory(lamrun)
