# Benchmark programs (not tests): run with scripts/benchmark.sh, results in Documentation/.
add_executable(gumBenchMeshModel BenchMeshModel.cxx)
target_link_libraries(gumBenchMeshModel PRIVATE gumCore)
