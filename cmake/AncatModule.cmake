# ancat_module(<name> SOURCES <files...> DEPENDS <targets...>)
#   One folder = one static library ancat_<name>, alias ancat::<name>.
function(ancat_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(ancat_${name} STATIC ${ARG_SOURCES})
  add_library(ancat::${name} ALIAS ancat_${name})
  target_include_directories(ancat_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(ancat_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ancat_build_flags)
endfunction()

# ancat_test(<name> SOURCES <files...> DEPENDS <targets...> LABEL <label>)
#   A GoogleTest executable whose tests are registered with CTest under <label>.
function(ancat_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main ancat_build_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()
