# northseek-bench: one Google Benchmark executable; each area adds a bench_<area>.cpp here (globbed).
find_package(benchmark REQUIRED)
file(GLOB NORTHSEEK_BENCH_SOURCES CONFIGURE_DEPENDS bench_*.cpp)
add_executable(northseek-bench ${NORTHSEEK_BENCH_SOURCES})
target_link_libraries(northseek-bench PRIVATE benchmark::benchmark_main northseek_core northseek_widgets
                                              northseek_resources Qt6::Widgets)
northseek_target_warnings(northseek-bench)
# The CLI's end-to-end figure (issue #3: `northseek-cli allan` on the 2.52 M-row CSV) is timed as a fresh process.
add_dependencies(northseek-bench northseek-cli)
target_compile_definitions(northseek-bench PRIVATE NORTHSEEK_CLI_PATH="$<TARGET_FILE:northseek-cli>")
