# The Blender add-on's headless test (addon_test.py), run when `blender` is installed (Debian's
# `blender` package, apt-get install blender). Without it the test reports itself skipped.
if(NOT RIVULET_BUILD_PLUGINS OR NOT TARGET rivulet_blender_zip)
  return()
endif()
find_program(RIVULET_BLENDER blender)
# Its own Blender user folders, so the add-on it installs stays out of the user's Blender.
set(out "${CMAKE_CURRENT_BINARY_DIR}/addon_test")
if(RIVULET_BLENDER)
  add_test(NAME plugins.blender.addon
           COMMAND "${CMAKE_COMMAND}" -E env "PATH=$<TARGET_FILE_DIR:rivulet>:$ENV{PATH}"
                   "BLENDER_USER_CONFIG=${out}/config" "BLENDER_USER_SCRIPTS=${out}/scripts"
                   "${RIVULET_BLENDER}" -b --factory-startup --python-exit-code 1
                   --python "${CMAKE_CURRENT_SOURCE_DIR}/addon_test.py" --
                   "${RIVULET_BLENDER_ZIP}" "${out}/work")
  set_tests_properties(plugins.blender.addon PROPERTIES LABELS long TIMEOUT 900
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL:")
else()
  add_test(NAME plugins.blender.addon
           COMMAND "${CMAKE_COMMAND}" -E echo
                   "SKIPPED: blender is not installed (apt-get install blender); see plugins/blender")
  set_tests_properties(plugins.blender.addon PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
