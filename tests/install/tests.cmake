# Install and packaging tests (docs/hardening.md): shell scripts run by ctest, not gtest cases.
# Not in a sanitizer build: its libraries need the sanitizer runtime in every consumer, and the
# package is made from the Release build. Nor in scripts/coverage.sh's build: its objects need
# libgcov in every consumer.
if(NOT MDESC_SANITIZE AND NOT CMAKE_CXX_FLAGS MATCHES "--coverage")
  add_test(NAME Install.PrefixHasEveryPartAndAConsumerBuilds
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
  add_test(NAME Package.DebInstallsIntoATempRootAndRuns
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/deb_test.sh ${PROJECT_BINARY_DIR})
  # Both read the whole build tree; the consumer build takes a minute on a loaded machine. Run
  # alone: a compiler beside them starves the live tests that hold the loop to 100 Hz.
  set_tests_properties(Install.PrefixHasEveryPartAndAConsumerBuilds Package.DebInstallsIntoATempRootAndRuns
                       PROPERTIES TIMEOUT 600 RESOURCE_LOCK mdesc_install RUN_SERIAL TRUE)
endif()
