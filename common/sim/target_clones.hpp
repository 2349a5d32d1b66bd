#pragma once
// GHOSTFLOW_TARGET_CLONES before a hot loop's function compiles it twice, for the project's
// baseline and for x86-64-v3 (AVX2, FMA), the copy chosen once at load time by what the CPU
// supports (GCC's target_clones). Elsewhere it compiles the baseline only: off x86-64, where those
// targets do not exist, and under clang (the fuzzing build, tests/fuzz), which wants a
// multiversioned member function's attribute on its out-of-line definition too.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define GHOSTFLOW_TARGET_CLONES [[gnu::target_clones("arch=x86-64-v3", "default")]]
#else
#define GHOSTFLOW_TARGET_CLONES
#endif
