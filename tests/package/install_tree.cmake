# Helpers for the cmake -P scripts of tests that consume an installed tree (tests/package,
# tests/csharp): run() and aclight_install_tree().

# run(cmd args...): runs a command, stops the script with its output when it fails; its stdout
# is left in RUN_OUTPUT.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(RUN_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

# aclight_install_tree(BUILD_DIR PREFIX): `cmake --install BUILD_DIR` into a fresh PREFIX.
function(aclight_install_tree build_dir prefix)
  file(REMOVE_RECURSE ${prefix})
  run(${CMAKE_COMMAND} --install ${build_dir} --prefix ${prefix})
endfunction()
