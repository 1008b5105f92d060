#pragma once
// What a kernel's fused evaluation returns for one pair.
namespace sph {

struct KernelValues {
  double W;  ///< W(r)
  double F;  ///< (1/r) dW/dr
};

}  // namespace sph
