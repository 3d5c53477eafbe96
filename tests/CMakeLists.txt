find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# The workplace's shared folder (referee meshcheck, real-world inputs): beside the checkout by
# default, else the workplace's fixed location (a clone made elsewhere, e.g. by CI).
set(_ila_shared "${PROJECT_SOURCE_DIR}/../shared")
if(NOT EXISTS "${_ila_shared}/tools/meshcheck" AND EXISTS "/work/shared/tools/meshcheck")
  set(_ila_shared "/work/shared")
endif()
set(ILA_SHARED_DIR "${_ila_shared}" CACHE PATH "shared folder with tools/meshcheck and data/")
if(NOT EXISTS "${ILA_SHARED_DIR}/tools/meshcheck")
  message(WARNING "ILA_SHARED_DIR=${ILA_SHARED_DIR} has no tools/meshcheck: the CLI tests that "
                  "use the referee will fail")
endif()

# Unit and property tests: every tests/unit/*.cpp goes into one binary (one link, fast to run).
file(GLOB ILA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(ila_tests ${ILA_TEST_SOURCES})
add_dependencies(ila_tests ila_gmsh)  # the .geo / STEP tests load the plugin
target_include_directories(ila_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ila_tests PRIVATE ila ila_flags GTest::gtest_main rapidcheck rapidcheck_gtest
                      Eigen3::Eigen TBB::tbb nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(ila_tests PRIVATE ILA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                           ILA_SHARED_DATA="${ILA_SHARED_DIR}/data"
                           ILA_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(ila_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# CLI tests: shell scripts under tests/cli, each run with the built `ila` and the referee.
file(GLOB ILA_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${ILA_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 900 ENVIRONMENT
    "ILA=$<TARGET_FILE:ila_cli>;ILA_SRC=${PROJECT_SOURCE_DIR};MESHCHECK=${ILA_SHARED_DIR}/tools/meshcheck;ILA_SHARED=${ILA_SHARED_DIR};ILA_TMP=${CMAKE_CURRENT_BINARY_DIR}/cli_tmp/${name}")
endforeach()
