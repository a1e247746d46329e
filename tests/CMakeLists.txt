# Cross-module verification against analytic references (docs/architecture §6).
ancat_test(ancat_verification_test
  SOURCES verification/cable_sag_test.cpp verification/beam_statics_test.cpp verification/tensioned_beam_modal_test.cpp
          verification/shape_finding_test.cpp
  DEPENDS ancat::simulation ancat::io LABEL verification)
target_compile_definitions(ancat_verification_test PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The module graph: CMake DEPENDS = the includes, no cycle, ADR 0002's table (issue #13).
add_test(NAME design.module_graph
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/design/module_graph_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(design.module_graph PROPERTIES LABELS unit)

if(ANCAT_BUILD_APPS)
  # Command-line behaviour: help, version, exit codes, one-line errors.
  add_test(NAME cli.behaviour COMMAND ${CMAKE_COMMAND} -E env ANCAT=$<TARGET_FILE:ancat>
           bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.behaviour PROPERTIES LABELS integration COST 30)
  # ancat validate: the EN 50318 case at full settings, and the start-point spread (each a few minutes,
  # so they run beside the other tests).
  foreach(part en50318 spread)
    add_test(NAME cli.validate_${part} COMMAND ${CMAKE_COMMAND} -E env ANCAT=$<TARGET_FILE:ancat>
             bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_test.sh ${PROJECT_SOURCE_DIR} ${part})
    # COST (s, measured): ctest starts the longest tests first, also on a clean clone without timings.
    set_tests_properties(cli.validate_${part} PROPERTIES LABELS integration COST 150)
  endforeach()
  # Every example of examples/README.md at short settings.
  add_test(NAME examples.short COMMAND ${CMAKE_COMMAND} -E env ANCAT=$<TARGET_FILE:ancat>
           bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/examples_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(examples.short PROPERTIES LABELS integration COST 60)
  # The key reference in the docs is the one generated from the parameter tables.
  add_test(NAME docs.configuration_keys COMMAND ${CMAKE_COMMAND} -E env ANCAT=$<TARGET_FILE:ancat>
           bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/configuration_keys_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.configuration_keys PROPERTIES LABELS unit)
  # Every command block of README.md and docs/use/*.md runs as written (short settings; issue #17).
  add_test(NAME docs.commands COMMAND ${CMAKE_COMMAND} -E env ANCAT=$<TARGET_FILE:ancat> BUILD=${PROJECT_BINARY_DIR}
           bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/commands_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.commands PROPERTIES LABELS integration COST 100)
endif()

ancat_test(ancat_dynamics_verification_test SOURCES dynamics/interaction_test.cpp dynamics/batched_runs_test.cpp
  dynamics/fused_pass_test.cpp
  dynamics/precision_test.cpp dynamics/guard_test.cpp
  DEPENDS ancat::simulation ancat::io LABEL verification)
target_compile_definitions(ancat_dynamics_verification_test PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every reader's fuzz harness replays its seed corpus and the regressions of `make fuzz` (issue #15).
add_subdirectory(fuzz)
