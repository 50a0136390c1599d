# gumBenchTableAxes: the pre-integration table's axes, uniform against placed on the transfer
# function (gum::ScalarAxis, gum::LengthAxis): build time and error against table size.
add_executable(gumBenchTableAxes "${CMAKE_CURRENT_LIST_DIR}/BenchTableAxes.cxx")
target_link_libraries(gumBenchTableAxes PRIVATE gumCore)
