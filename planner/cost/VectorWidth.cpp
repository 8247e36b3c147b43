#include "cost/VectorWidth.h"

#include <atomic>

namespace fp {

namespace {
std::atomic<bool> allowed{true};

bool cpuHasAvx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    // libgcc's check includes the OS's saving of the YMM registers (XGETBV).
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}
} // namespace

bool costUsesAvx2() {
    static const bool supported = cpuHasAvx2();
    return supported && allowed.load(std::memory_order_relaxed);
}

void allowCostAvx2(bool a) { allowed.store(a, std::memory_order_relaxed); }

} // namespace fp
