#pragma once

namespace fp {

// Whether the cost's vector kernels (the safety sweep, the altitude samples on a grid) run four lanes at a time
// with AVX2 instead of two with SSE2: when the CPU and the OS support AVX2, unless turned off. Both kernels do
// the same IEEE operations lane by lane (no fused multiply-add), so the costs, and the plans, are the same bit for
// bit either way; tests/tst_cost_fast.cpp compares both against the scalar reference.
bool costUsesAvx2();
// Tests: allow (the default) or forbid the AVX2 kernels in this process.
void allowCostAvx2(bool allowed);

} // namespace fp
