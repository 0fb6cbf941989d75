find_package(benchmark REQUIRED)
add_executable(bench_mesh bench_mesh.cpp)
target_compile_options(bench_mesh PRIVATE ${SEALOAD_WARNINGS})
target_link_libraries(bench_mesh PRIVATE seaload_hydrostatics benchmark::benchmark)
