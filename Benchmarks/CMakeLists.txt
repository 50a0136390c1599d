# Benchmark programs (not tests): scripts/benchmark.sh runs every gumBench* program and writes
# its CSV (and plot, if Benchmarks/plot_<program>.py exists) to Documentation/benchmarks/.
# One <Name>.cmake file per benchmark program defines its target.
file(GLOB gum_benchmark_definitions CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach (definition IN LISTS gum_benchmark_definitions)
  include("${definition}")
endforeach ()
