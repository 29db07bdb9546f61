# Warnings, ccache and the interface target that carries them.
find_program(LAM_CCACHE ccache)
if(LAM_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LAM_CCACHE})
endif()

add_library(lam_warnings INTERFACE)
target_compile_options(lam_warnings INTERFACE -Wall -Wextra -Wpedantic)
