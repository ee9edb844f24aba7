# SPDX-License-Identifier: GPL-3.0-or-later
# Checks of what `install()` ships (packaging/Install.cmake) and of the build without Qt.
# Each runs check.sh; exit 77 = skipped because a validator is not installed
# (packaging/install-deps.sh installs them all).
set(OCEANRL_CHECK bash ${CMAKE_CURRENT_SOURCE_DIR}/check.sh)
set(OCEANRL_DESKTOP_DIR ${PROJECT_SOURCE_DIR}/resources/desktop)
add_test(NAME packaging.desktop_entry_valid
  COMMAND ${OCEANRL_CHECK} desktop ${OCEANRL_DESKTOP_DIR}/io.github.oceanrl.OceanRL.desktop)
add_test(NAME packaging.metainfo_valid
  COMMAND ${OCEANRL_CHECK} metainfo ${PROJECT_BINARY_DIR}/io.github.oceanrl.OceanRL.metainfo.xml)
add_test(NAME packaging.policy_mime_type
  COMMAND ${OCEANRL_CHECK} mime ${OCEANRL_DESKTOP_DIR}/io.github.oceanrl.OceanRL.mime.xml)
add_test(NAME packaging.sources_follow_clang_format
  COMMAND ${OCEANRL_CHECK} format ${PROJECT_SOURCE_DIR})
set(OCEANRL_PACKAGING_TESTS packaging.desktop_entry_valid packaging.metainfo_valid
  packaging.policy_mime_type packaging.sources_follow_clang_format)
if(OCEANRL_GUI)
  # The completion is checked against the full program (its render command and --plots).
  add_test(NAME packaging.bash_completion_matches_options
    COMMAND ${OCEANRL_CHECK} completion $<TARGET_FILE:oceanrl>
      ${PROJECT_SOURCE_DIR}/resources/completion/oceanrl.bash)
  list(APPEND OCEANRL_PACKAGING_TESTS packaging.bash_completion_matches_options)
else()
  add_test(NAME nogui.links_no_qt_and_refuses_pictures
    COMMAND ${OCEANRL_CHECK} nogui $<TARGET_FILE:oceanrl>)
  list(APPEND OCEANRL_PACKAGING_TESTS nogui.links_no_qt_and_refuses_pictures)
endif()
set_tests_properties(${OCEANRL_PACKAGING_TESTS} PROPERTIES SKIP_RETURN_CODE 77)
