# gumBenchConvexify: convexification time and imaginary cells per mesh and size (CSV on stdout).
add_executable(gumBenchConvexify "${CMAKE_CURRENT_LIST_DIR}/BenchConvexify.cxx")
target_link_libraries(gumBenchConvexify PRIVATE gumCore)
