# Fuzz harnesses of every reader (issue #15 item 1). Each harness is one source defining
# LLVMFuzzerTestOneInput; it is built twice:
#   - ancat_fuzz_replay_<name> (every build): replays the seed corpus and the regressions found by
#     `make fuzz` (tests/fuzz/corpus/<name>/, tests/fuzz/regressions/<name>/) as the ctest
#     fuzz.<name> — under the sanitizers in the asan build;
#   - ancat_fuzz_<name> (ANCAT_FUZZ=ON, clang, the `fuzz` preset): the libFuzzer executable.
set(ANCAT_FUZZ_HARNESSES config damping_csv identify hdf5_record samples)
set(ANCAT_FUZZ_DEPENDS_config ancat::io ancat::simulation)
set(ANCAT_FUZZ_DEPENDS_damping_csv ancat::io ancat::damping)
set(ANCAT_FUZZ_DEPENDS_identify ancat::io)
set(ANCAT_FUZZ_DEPENDS_hdf5_record ancat::io)
set(ANCAT_FUZZ_DEPENDS_samples ancat::campaign)

add_library(ancat_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(ancat_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancat_fuzz_support PUBLIC ancat::core PRIVATE ancat_build_flags)

foreach(name IN LISTS ANCAT_FUZZ_HARNESSES)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(ANCAT_FUZZ)
    add_executable(ancat_fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(ancat_fuzz_${name} PRIVATE ancat_fuzz_support ${ANCAT_FUZZ_DEPENDS_${name}} ancat_build_flags)
    target_link_options(ancat_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(ancat_fuzz_${name} PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  else()
    add_executable(ancat_fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
    target_link_libraries(ancat_fuzz_replay_${name} PRIVATE ancat_fuzz_support ${ANCAT_FUZZ_DEPENDS_${name}}
                                                          ancat_build_flags)
    target_compile_definitions(ancat_fuzz_replay_${name} PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME fuzz.${name} COMMAND ancat_fuzz_replay_${name} ${corpus} ${regressions})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endforeach()
