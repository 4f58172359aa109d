# kinegen generate for a random URDF of write_random_arms --urdf, whose tip link (a side branch
# makes it one of two leaves) is in the .tip file beside it: -DKINEGEN -DURDF -DNAME -DOUT.
string(REGEX REPLACE "\\.urdf$" ".tip" tip_file "${URDF}")
file(READ ${tip_file} tip)
execute_process(COMMAND ${KINEGEN} generate ${URDF} --base base --tip ${tip} --name ${NAME}
                        -o ${OUT} --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "kinegen generate ${URDF} --tip ${tip} failed (${rc})")
endif()
