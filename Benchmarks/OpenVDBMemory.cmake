# gumOpenVDBMemory: OpenVDB's tolerance-pruned tree of a volume, the memory comparison of
# Benchmarks/gumBenchAdaptiveTexture.py. Built only when OpenVDB (Debian libopenvdb-dev) and TBB
# are found (with Imath); never a dependency of gum or its tests (no gumBench prefix: benchmark.sh does not
# run it on its own, gumBenchAdaptiveTexture.py calls it).
find_path(GUM_OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
find_library(GUM_OPENVDB_LIBRARY openvdb)
find_library(GUM_TBB_LIBRARY tbb)
find_library(GUM_IMATH_LIBRARY NAMES Imath Imath-3_1)
if (GUM_OPENVDB_INCLUDE_DIR AND GUM_OPENVDB_LIBRARY AND GUM_TBB_LIBRARY AND GUM_IMATH_LIBRARY)
  # EXCLUDE_FROM_ALL: the suite never builds it; the benchmark builds it when it needs it
  add_executable(gumOpenVDBMemory EXCLUDE_FROM_ALL "${CMAKE_CURRENT_LIST_DIR}/OpenVDBMemory.cxx")
  target_include_directories(gumOpenVDBMemory PRIVATE "${GUM_OPENVDB_INCLUDE_DIR}")
  target_link_libraries(gumOpenVDBMemory PRIVATE "${GUM_OPENVDB_LIBRARY}" "${GUM_TBB_LIBRARY}"
    "${GUM_IMATH_LIBRARY}")
  target_compile_features(gumOpenVDBMemory PRIVATE cxx_std_17)
endif ()
