add_executable(gumBenchMeshModel "${CMAKE_CURRENT_LIST_DIR}/BenchMeshModel.cxx")
target_link_libraries(gumBenchMeshModel PRIVATE gumCore)
