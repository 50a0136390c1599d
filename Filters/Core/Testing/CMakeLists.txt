# GoogleTest unit tests of the VTK-free core: hand-built meshes of a few cells, fixed seeds.
# Every Test*.cxx here belongs to the one test program.
file(GLOB gum_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
add_executable(gumCoreTests ${gum_core_tests})
target_link_libraries(gumCoreTests PRIVATE gumCore GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(gumCoreTests
  TEST_PREFIX "Core."
  PROPERTIES LABELS "Core"
  DISCOVERY_TIMEOUT 60)
