# Runs a firmware ELF on QEMU's mps2-an386 (Cortex-M4F) with semihosting, its console into
# OUT, then the host comparison. EXPECT=pass: both succeed; EXPECT=fail: the firmware runs
# to completion but the comparison reports a wrong law (exit 1).
# Arguments: QEMU, ELF, OUT, COMPARE, EXPECT.
file(REMOVE ${OUT})
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -nographic -monitor none -serial none -chardev
          file,id=semihost,path=${OUT} -semihosting-config
          enable=on,target=native,chardev=semihost -kernel ${ELF}
  RESULT_VARIABLE qemu_rc TIMEOUT 120)
if(NOT qemu_rc EQUAL 0)
  message(FATAL_ERROR "QEMU failed (${qemu_rc}) running ${ELF}")
endif()
execute_process(COMMAND ${COMPARE} ${OUT} RESULT_VARIABLE cmp_rc)
if(EXPECT STREQUAL "pass" AND NOT cmp_rc EQUAL 0)
  message(FATAL_ERROR "the target's float law disagrees with the host (${cmp_rc})")
elseif(EXPECT STREQUAL "fail" AND NOT cmp_rc EQUAL 1)
  message(FATAL_ERROR "a deliberately wrong law was not detected (compare exit ${cmp_rc})")
endif()
