# Reference renderer: render time against mesh size, image size, projection and shader.
add_executable(gumBenchReferenceRenderer "${CMAKE_CURRENT_LIST_DIR}/BenchReferenceRenderer.cxx")
target_link_libraries(gumBenchReferenceRenderer PRIVATE gumCore)
