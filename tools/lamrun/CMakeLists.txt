add_executable(lamrun main.cpp commands.cpp)
target_link_libraries(lamrun PRIVATE lam::dsl lam::core CLI11::CLI11 fmt::fmt lam_warnings)
target_compile_definitions(lamrun PRIVATE LAM_VERSION="${PROJECT_VERSION}")
install(TARGETS lamrun RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
