// quadtwist test firmware — reset handler and vector table for the Cortex-M4F of QEMU's
// mps2-an386: copy .data, zero .bss, enable the FPU (CP10/CP11 full access), run the static
// constructors, call fw_main, report its status through semihosting.
#include <stdint.h>

#include "semihost.hpp"

extern "C" {
extern uint32_t __data_load, __data_start, __data_end, __bss_start__, __bss_end__, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int fw_main();  // main.cpp (C++ forbids calling main itself)
void Reset_Handler();
void Fault_Handler();
}

void Reset_Handler() {
  const uint32_t* src = &__data_load;
  for (uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start__; dst < &__bss_end__;) *dst++ = 0;
  volatile uint32_t* const cpacr = reinterpret_cast<volatile uint32_t*>(0xE000ED88);
  *cpacr = *cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  quadtwist::fw::exit(fw_main());
}

void Fault_Handler() {
  quadtwist::fw::write0("fault\n");
  quadtwist::fw::exit(3);
}

// Initial SP, reset, NMI, HardFault, MemManage, BusFault, UsageFault.
__attribute__((section(".vectors"), used)) const void* const kVectors[7] = {
    &__stack_top,
    reinterpret_cast<const void*>(&Reset_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
};
