# Google Benchmark microbenchmarks of the CPU-side hot paths.
file(GLOB MICRO_SOURCES CONFIGURE_DEPENDS *.cpp)
if(MICRO_SOURCES)
  add_executable(dimple_microbench ${MICRO_SOURCES})
  target_link_libraries(dimple_microbench PRIVATE dimple_core benchmark::benchmark_main)
endif()
