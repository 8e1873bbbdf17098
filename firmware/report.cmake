# Writes the firmware's code size (arm-none-eabi-size) and stack use (-fstack-usage) to OUT
# and prints it. Arguments: SIZE, DIR, OUT.
execute_process(COMMAND ${SIZE} ${DIR}/law_step.o ${DIR}/startup.o ${DIR}/main.o ${DIR}/fw.elf
                OUTPUT_VARIABLE size_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "arm-none-eabi-size failed")
endif()
set(report "Code size (bytes; law_step.o is the whole float law, compute + advance):\n${size_out}\n")
string(APPEND report "Stack use per function (bytes, -fstack-usage):\n")
foreach(su law_step main startup)
  file(READ ${DIR}/${su}.su su_text)
  string(APPEND report "${su_text}")
endforeach()
file(WRITE ${OUT} "${report}")
message(STATUS "${report}")
