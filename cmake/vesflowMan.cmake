# cmake -DVESFLOW_BIN=... -DHELP2MAN=... -DOUT_DIR=... -DVERSION=... -P vesflowMan.cmake
# vesflow.1 from `vesflow --help`, and vesflow-<command>.1 from
# `vesflow <command> --help` for every command that `vesflow --help` lists.
file(MAKE_DIRECTORY ${OUT_DIR}/wrap)
execute_process(COMMAND ${VESFLOW_BIN} --help OUTPUT_VARIABLE usage RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vesflow --help failed (${rc})")
endif()
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${VERSION}
  "--name=bifurcation analysis of fluid vesicles in shear flow"
  -o ${OUT_DIR}/vesflow.1 ${VESFLOW_BIN} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man vesflow failed")
endif()
string(REGEX REPLACE ".*\ncommands:\n" "" cmds "${usage}")
string(REGEX REPLACE "\n\n.*" "" cmds "${cmds}")
string(REPLACE "\n" ";" cmds "${cmds}")
foreach(line ${cmds})
  if(NOT line MATCHES "^  ([a-z0-9-]+) +(.*)$")
    continue()
  endif()
  set(cmd ${CMAKE_MATCH_1})
  set(summary ${CMAKE_MATCH_2})
  set(wrap ${OUT_DIR}/wrap/vesflow-${cmd})
  file(WRITE ${wrap} "#!/bin/sh\nexec '${VESFLOW_BIN}' ${cmd} \"$@\"\n")
  file(CHMOD ${wrap} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
       GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${VERSION}
    "--name=${summary}" -o ${OUT_DIR}/vesflow-${cmd}.1 ${wrap} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man vesflow ${cmd} failed")
  endif()
endforeach()
