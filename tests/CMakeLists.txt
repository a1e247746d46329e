# Cross-module verification against analytic references (docs/architecture §6).
ancat_test(ancat_verification_test
  SOURCES verification/cable_sag_test.cpp verification/beam_statics_test.cpp verification/tensioned_beam_modal_test.cpp
          verification/shape_finding_test.cpp
  DEPENDS ancat::simulation ancat::io LABEL verification)
target_compile_definitions(ancat_verification_test PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(ANCAT_BUILD_APPS)
  # Command-line behaviour: help, version, exit codes, one-line errors.
  add_test(NAME cli.behaviour COMMAND ${CMAKE_COMMAND} -E env ANCAT=$<TARGET_FILE:ancat>
           bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.behaviour PROPERTIES LABELS integration)
endif()

ancat_test(ancat_dynamics_verification_test SOURCES dynamics/interaction_test.cpp
  DEPENDS ancat::simulation ancat::io LABEL verification)
target_compile_definitions(ancat_dynamics_verification_test PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
