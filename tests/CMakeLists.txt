# orient's test suite: GoogleTest through ctest.
#   tests/test_*.cpp            property tests (one executable per file)
#   tests/glm_crosscheck_*.cpp  comparisons with GLM (one executable per file)
#   header_selfcontained        one generated translation unit per public header
#   package_*                   consumer projects built against orient
#   mixed_march                 the same calls from a baseline and an x86-64-v3 translation
#                               unit of one program, compared bit for bit (x86-64 only)

find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  find_package(GTest QUIET)
endif()
if(NOT TARGET GTest::gtest_main)
  message(FATAL_ERROR "orient tests need GoogleTest: install the Debian package libgtest-dev "
                      "(or configure with -DORIENT_BUILD_TESTS=OFF)")
endif()
find_package(glm CONFIG QUIET)
if(NOT TARGET glm::glm)
  message(FATAL_ERROR "orient tests need GLM for the cross-checks: install the Debian package "
                      "libglm-dev (or configure with -DORIENT_BUILD_TESTS=OFF)")
endif()
include(GoogleTest)

# Builds with -ffast-math (in CMAKE_CXX_FLAGS or the build type's flags) tell the tests so:
# ORIENT_TEST_FAST_MATH=1 (g++ and clang++ also predefine __FAST_MATH__ there).
string(TOUPPER "${CMAKE_BUILD_TYPE}" orient_build_type)
if(" ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${orient_build_type}} " MATCHES " -ffast-math ")
  set(orient_test_definitions ORIENT_TEST_FAST_MATH=1)
else()
  set(orient_test_definitions "")
endif()

file(GLOB orient_test_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/glm_crosscheck_*.cpp")
list(SORT orient_test_sources)
foreach(source IN LISTS orient_test_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  # Every test counts ORIENT_ASSERT failures instead of aborting (support/assert_hook.hpp).
  target_compile_options(${name} PRIVATE -include "${CMAKE_CURRENT_SOURCE_DIR}/support/assert_hook.hpp")
  target_link_libraries(${name} PRIVATE orient::orient orient_warnings glm::glm GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${orient_test_definitions})
  if(name MATCHES "^glm_crosscheck_")
    set(label glm)
  else()
    set(label property)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endforeach()

# Results that do not depend on -march: mixed_march_cases.hpp compiled twice into one
# program, for the baseline x86-64 (baseline.cpp) and for x86-64-v3 (v3.cpp), both without
# FMA contraction; main.cpp compares the two units' results bit for bit and checks
# orient::active_batch_path() against the CPU. The v3 unit runs only on CPUs with AVX2 and FMA.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(mixed_dir "${CMAKE_CURRENT_SOURCE_DIR}/mixed_march")
  add_executable(mixed_march "${mixed_dir}/main.cpp" "${mixed_dir}/baseline.cpp" "${mixed_dir}/v3.cpp")
  target_include_directories(mixed_march PRIVATE "${mixed_dir}")
  target_link_libraries(mixed_march PRIVATE orient::orient orient_warnings)
  target_compile_definitions(mixed_march PRIVATE ${orient_test_definitions})
  set_source_files_properties("${mixed_dir}/baseline.cpp" PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
  set_source_files_properties("${mixed_dir}/v3.cpp" PROPERTIES
                              COMPILE_OPTIONS "-ffp-contract=off;-march=x86-64-v3")
  add_test(NAME mixed_march COMMAND mixed_march)
  set_tests_properties(mixed_march PROPERTIES LABELS march)
endif()

# Each public header compiles on its own, with orient's default configuration.
file(GLOB orient_public_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/orient/*.hpp")
set(header_tus "")
foreach(header IN LISTS orient_public_headers)
  get_filename_component(stem "${header}" NAME_WE)
  set(tu "${CMAKE_CURRENT_BINARY_DIR}/header_tu/${stem}.cpp")
  file(CONFIGURE OUTPUT "${tu}" CONTENT "#include <orient/${stem}.hpp>\n#include <orient/${stem}.hpp>  // include guard works\nint orient_header_tu_${stem}() { return 0; }\n")
  list(APPEND header_tus "${tu}")
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/header_tu/main.cpp"
     CONTENT "int main() { return 0; }\n")
add_executable(header_selfcontained ${header_tus} "${CMAKE_CURRENT_BINARY_DIR}/header_tu/main.cpp")
target_link_libraries(header_selfcontained PRIVATE orient::orient orient_warnings glm::glm)
add_test(NAME header_selfcontained COMMAND header_selfcontained)
set_tests_properties(header_selfcontained PROPERTIES LABELS package)

# Packaging: a consumer configured against the installed package, and one that uses
# add_subdirectory. Each configures, builds and runs a tiny program.
set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/package")
set(package_common
  -DORIENT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DORIENT_BINARY_DIR=${PROJECT_BINARY_DIR}
  -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
  -DWORK_DIR=${package_dir}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DGENERATOR=${CMAKE_GENERATOR})
add_test(NAME package_find_package
         COMMAND ${CMAKE_COMMAND} ${package_common} -DMODE=find_package
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake")
add_test(NAME package_add_subdirectory
         COMMAND ${CMAKE_COMMAND} ${package_common} -DMODE=add_subdirectory
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake")
add_test(NAME package_fetchcontent
         COMMAND ${CMAKE_COMMAND} ${package_common} -DMODE=fetchcontent
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake")
set_tests_properties(package_fetchcontent PROPERTIES SKIP_REGULAR_EXPRESSION "package_fetchcontent skipped")
set_tests_properties(package_find_package package_add_subdirectory package_fetchcontent PROPERTIES LABELS package)
