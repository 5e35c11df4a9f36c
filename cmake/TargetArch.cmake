# The instruction set the build targets. GRAINLAB_ARCH=auto (the default) takes x86-64-v3
# (AVX2, FMA, BMI2) when both the compiler and the CPU building it support it, else the
# compiler's default; any other value is passed to -march as it is ("" for none).
#
# The choice changes speed, never results: -ffp-contract=off (CMakeLists.txt) keeps the
# compiler from fusing a multiply and an add into an FMA, and without -ffast-math vectorised
# arithmetic rounds exactly as scalar arithmetic does. A run gives the same bits with any
# GRAINLAB_ARCH (docs/performance.md, Build).
set(GRAINLAB_ARCH "auto" CACHE STRING "-march value: auto, a level such as x86-64-v3, or empty")

if(GRAINLAB_ARCH STREQUAL "auto")
  set(_grainlab_arch "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag(-march=x86-64-v3 GRAINLAB_COMPILER_HAS_X86_64_V3)
    if(GRAINLAB_COMPILER_HAS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
      try_run(_grainlab_v3_run _grainlab_v3_compiled
              SOURCES "${CMAKE_CURRENT_LIST_DIR}/cpu_supports_x86_64_v3.cpp")
      if(_grainlab_v3_compiled AND _grainlab_v3_run EQUAL 0)
        set(_grainlab_arch "x86-64-v3")
      endif()
    endif()
  endif()
else()
  set(_grainlab_arch "${GRAINLAB_ARCH}")
endif()

if(_grainlab_arch)
  add_compile_options(-march=${_grainlab_arch})
  message(STATUS "grainlab: -march=${_grainlab_arch}")
else()
  message(STATUS "grainlab: the compiler's default instruction set")
endif()
