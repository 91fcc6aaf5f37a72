// Configure-time probe (cmake/InstructionSet.cmake): exits 0 when the machine running it has
// the x86-64-v3 instructions (AVX2, FMA, BMI1/2, F16C, LZCNT, MOVBE). Built for the baseline, so
// it runs everywhere and answers rather than faulting.
int main() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3") ? 0 : 1;
}
