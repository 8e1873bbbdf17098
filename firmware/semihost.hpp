// quadtwist test firmware — Arm semihosting (the host debugger interface QEMU implements
// with -semihosting-config enable=on): `bkpt 0xAB` with the operation in r0 and its
// argument in r1. SYS_WRITE0 (0x04) prints a NUL-terminated string, SYS_EXIT_EXTENDED
// (0x20) ends the emulation with an exit status.
#pragma once

#include <stdint.h>

namespace quadtwist::fw {

inline int32_t semihost(int32_t op, const void* arg) noexcept {
  register int32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write0(const char* s) noexcept { (void)semihost(0x04, s); }

[[noreturn]] inline void exit(int32_t status) noexcept {
  // ADP_Stopped_ApplicationExit with the status as its subcode.
  const int32_t block[2] = {0x20026, status};
  (void)semihost(0x20, block);
  for (;;) {
  }
}

}  // namespace quadtwist::fw
