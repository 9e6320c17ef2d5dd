grainwave_module(NAME dem LIBS grainwave::common Eigen3::Eigen OpenMP::OpenMP_CXX)
grainwave_generate_laws(grainwave_dem)
# sqrt/log need not set errno in the engine: lets the compiler emit sqrt inline and hoist
# loop-invariant maths out of the contact loop (results are unchanged: IEEE sqrt either way).
target_compile_options(grainwave_dem PRIVATE -fno-math-errno)
# The vector kernels carry `#pragma GCC target`, which clang (the fuzz preset) does not honour:
# there the same target features come from the command line, for these files only (the CPU is
# still checked at run time before they are called).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set_source_files_properties(simd/pass_avx512.cpp simd/batch_particle_step.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw")
  set_source_files_properties(simd/pass_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
endif()
