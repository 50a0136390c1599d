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

# gumFuzz (Fuzz/gumFuzz.cxx): seeded small broken meshes through clean -> properties ->
# convexify -> edge collapse -> sort -> reference renderer, plus the committed corpus of inputs
# that once failed (Testing/Data/FuzzCorpus). Long runs: gumFuzz --iterations 100000 --seed S.
# Also built and run by the sanitizer test (Testing/Sanitizers).
add_executable(gumFuzz "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/gumFuzz.cxx")
target_link_libraries(gumFuzz PRIVATE gumCore)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gumFuzz PRIVATE -Wall -Wextra)
endif ()
# GUM_FUZZ_ITERATIONS shortens or lengthens the ctest run (default 300 seeds)
set(GUM_FUZZ_ITERATIONS 300 CACHE STRING "Seeds gumFuzz runs in the Core.Fuzz test")
add_test(NAME Core.Fuzz
  COMMAND gumFuzz --iterations "${GUM_FUZZ_ITERATIONS}" --seed 1 --stage-seconds 20
          --corpus "${CMAKE_CURRENT_SOURCE_DIR}/../../../Testing/Data/FuzzCorpus")
set_tests_properties(Core.Fuzz PROPERTIES LABELS "Core;Fuzz" TIMEOUT 300)
