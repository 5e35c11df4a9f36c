// Exit status 0 when the CPU running it supports x86-64-v3 (cmake/TargetArch.cmake).
int main() { return __builtin_cpu_supports("x86-64-v3") ? 0 : 1; }
