# gumCoreTestSupport: what the core tests and the benchmarks share and the shipped core does not
# contain (the sort oracle, the sort tests' meshes and viewpoints in SortTestSupport.h)
add_library(gumCoreTestSupport STATIC "${CMAKE_CURRENT_SOURCE_DIR}/SortOracle.cxx")
target_include_directories(gumCoreTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gumCoreTestSupport PUBLIC gumCore)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gumCoreTestSupport PRIVATE -Wall -Wextra)
endif ()
if (NOT BUILD_TESTING)
  return ()
endif ()

# GoogleTest unit tests of the VTK-free core: hand-built meshes of a few cells, fixed seeds.
# Every Test*.cxx here belongs to the one test program.
file(GLOB gum_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
add_executable(gumCoreTests ${gum_core_tests})
target_link_libraries(gumCoreTests PRIVATE gumCoreTestSupport GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(gumCoreTests
  TEST_PREFIX "Core."
  PROPERTIES LABELS "Core"
  DISCOVERY_TIMEOUT 60)
