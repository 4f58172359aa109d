# The team's contract checker on random arms (tests/support/random_arm.hpp), beyond robots/: the
# JSON's factored determinant and the generated header against its independent numeric DH.
#   cmake -DWRITER=... -DKINEGEN=... -DCHECK=... -DWORK=... -DSEEDS=1,2,3 -P contract_check_random_arms.cmake
file(REMOVE_RECURSE ${WORK})
string(REPLACE "," ";" seeds "${SEEDS}")
execute_process(COMMAND ${WRITER} ${WORK} ${seeds} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "write_random_arms failed")
endif()
file(GLOB specs ${WORK}/*.yaml)
list(SORT specs)
execute_process(COMMAND /usr/bin/python3 ${CHECK} --kinegen ${KINEGEN} ${specs}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the contract checker failed on a random arm (its spec is in ${WORK})")
endif()
