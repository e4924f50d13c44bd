# Benchmark-only peer: a Hermite–Simpson collocation NLP solved by IPOPT. Never linked into the product.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
if(NOT IPOPT_FOUND)
  message(STATUS "ipopt not found (coinor-libipopt-dev): the solver-vs-IPOPT benchmark is not built")
  return()
endif()

add_library(poinsot_ipopt_peer STATIC hs_nlp.cpp peer.cpp)
target_include_directories(poinsot_ipopt_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(poinsot_ipopt_peer PUBLIC poinsot::solver PRIVATE PkgConfig::IPOPT poinsot::warnings)

add_executable(bench_peer bench_peer.cpp)
target_link_libraries(bench_peer PRIVATE poinsot_ipopt_peer benchmark::benchmark poinsot::warnings)

if(TARGET GTest::gtest_main)
  add_executable(test_ipopt_peer test_peer.cpp)
  target_link_libraries(test_ipopt_peer PRIVATE poinsot_ipopt_peer GTest::gtest_main poinsot::warnings)
  gtest_discover_tests(test_ipopt_peer PROPERTIES LABELS "bench" DISCOVERY_TIMEOUT 60)
endif()
