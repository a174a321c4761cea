# The Blender add-on's headless test (addon_test.py), run when `blender` is installed (Debian's
# `blender` package, apt-get install blender). Without it the test reports itself skipped.
find_program(RIVULET_BLENDER blender)
# Debian's Blender takes its Python's prefix from the first `python3` on PATH: a pyenv or venv
# python3 there gives Blender a Python without Debian's numpy. The tests see only `rivulet` and
# the system's folders.
set(rivulet_blender_path "/usr/local/bin:/usr/bin:/bin")
# Blender's compositor reads every layer of a comp EXR, pixel for pixel as oiiotool does, and its
# Cryptomatte node picks a drop (comp_layers_test.py): the CLI's, so it
# runs whether or not the plugins are built.
if(RIVULET_BLENDER)
  add_test(NAME plugins.blender.comp_layers
           COMMAND "${CMAKE_COMMAND}" -E env "PATH=$<TARGET_FILE_DIR:rivulet>:${rivulet_blender_path}"
                   "${RIVULET_BLENDER}" -b --factory-startup --python-exit-code 1
                   --python "${CMAKE_CURRENT_SOURCE_DIR}/comp_layers_test.py" --
                   "${CMAKE_CURRENT_BINARY_DIR}/comp_layers_test")
  set_tests_properties(plugins.blender.comp_layers PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL:")
else()
  add_test(NAME plugins.blender.comp_layers
           COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: blender is not installed (apt-get install blender)")
  set_tests_properties(plugins.blender.comp_layers PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
if(NOT RIVULET_BUILD_PLUGINS OR NOT TARGET rivulet_blender_zip)
  return()
endif()
# Its own Blender user folders, so the add-on it installs stays out of the user's Blender.
set(out "${CMAKE_CURRENT_BINARY_DIR}/addon_test")
if(RIVULET_BLENDER)
  add_test(NAME plugins.blender.addon
           COMMAND "${CMAKE_COMMAND}" -E env "PATH=$<TARGET_FILE_DIR:rivulet>:${rivulet_blender_path}"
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
