// The batched kernels for the avx512 instruction set (solver/CMakeLists.txt sets its
// flags); the code is frf_kernel_body.h.
#define RINGTIRE_KERNEL_NAME inextensible_block_avx512
#define RINGTIRE_EXT_KERNEL_NAME extensible_block_avx512
#define RINGTIRE_KERNEL_LANES 16
#include "solver/frf_kernel_body.h"
