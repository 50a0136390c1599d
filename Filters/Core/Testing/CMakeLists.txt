# GoogleTest unit tests of the VTK-free core: hand-built meshes of a few cells, fixed seeds.
set(gum_core_tests
  TestPredicates
  TestTetMesh
  TestTetrahedralize
  TestCleanTetrahedra
  TestMeshProperties
  TestGenerators)
add_executable(gumCoreTests ${gum_core_tests_sources})
foreach (t IN LISTS gum_core_tests)
  target_sources(gumCoreTests PRIVATE ${t}.cxx)
endforeach ()
target_link_libraries(gumCoreTests PRIVATE gumCore GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(gumCoreTests
  TEST_PREFIX "Core."
  PROPERTIES LABELS "Core"
  DISCOVERY_TIMEOUT 60)
