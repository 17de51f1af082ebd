# Runs Doxygen with the API reference's configuration on a header with one undocumented function
# and succeeds only if Doxygen fails naming it: the reference's warnings-as-errors can fail.
# -DDOXYGEN=... -DDOXYFILE=... -DFIXTURE=... -DNAMESPACES=... -DSCRATCH=... (the namespaces
# are documented, as in the reference: Doxygen warns only about members of documented ones).
file(MAKE_DIRECTORY "${SCRATCH}")
file(WRITE "${SCRATCH}/Doxyfile" "@INCLUDE = ${DOXYFILE}\nINPUT = ${FIXTURE} ${NAMESPACES}\n"
                                 "USE_MDFILE_AS_MAINPAGE =\nOUTPUT_DIRECTORY = ${SCRATCH}\n")
execute_process(COMMAND "${DOXYGEN}" "${SCRATCH}/Doxyfile" RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0)
  message(FATAL_ERROR "Doxygen accepted an undocumented function:\n${out}${err}")
endif()
if(NOT err MATCHES "undocumentedFunction" OR err MATCHES "[^n]documentedFunction")
  message(FATAL_ERROR "Doxygen failed, but not (only) on the undocumented function:\n${err}")
endif()
message(STATUS "Doxygen refused the undocumented function: ${err}")
