#pragma once
// What evaluate_named_block needs besides the batched kernels (frf_kernel.h): the extensible ring's
// transfer matrix with its n-series over the orders |n| >= 2 and the tail summed by the kernel,
// and the named functions from a transfer matrix.
#include <ringtire/frf_functions.h>
#include <ringtire/transfer.h>

#include <span>

namespace ringtire::detail {

/// T at omega [rad/s] from the orders n = -1, 0, 1 (as evaluate_transfer) plus ring[a][b], the sum
/// of the orders |n| >= 2 and of the tail in the ring-ring block (a, b = w, v: T(1, 1), T(1, 0),
/// T(0, 1), T(0, 0)); sets out.finite.
void extensible_transfer_from_ring_sum(const FrfModel& model, double omega_rad_s,
                                       const cdouble (&ring)[2][2], TransferMatrix& out);

/// The functions fns at omega [rad/s] from the model's transfer matrix `free` at omega, as
/// evaluate_named gives them; false when any is not finite.
bool named_from_transfer(const FrfModel& model, const TransferMatrix& free, double omega_rad_s,
                         std::span<const FunctionInfo* const> fns, Quantity quantity,
                         std::span<cdouble> out);

}  // namespace ringtire::detail
