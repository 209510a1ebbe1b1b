#pragma once
// An AnnEos sampled once onto a bicubic Hermite table over its training box (model.md §7.7), for codes
// that evaluate the EOS at every particle and step: inside the box a state costs its cell's four nodes
// instead of the net's forward pass. Each node holds the net's value and its analytic first derivatives;
// the cross derivative is the central difference of the analytic one (12 doubles a node: 6.3 MB at
// 257 x 257). The interpolant is C1 across cells and its error falls as the fourth power of the node
// spacing: max_error() measures it against the net inside every cell. Outside the box the scene's policy
// holds as for the net: "error" refuses the batch before writing anything, "warn" evaluates the net as
// given, "clamp" the table at the nearest state of the box (continuous across its edge). A call that asks
// for derivatives is answered by the net, values and derivatives alike.
#include <array>
#include <span>
#include <vector>

#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos {

class AnnTableEos {
 public:
  // nodes along rho and along E, each 2 ... 1025 (InputError otherwise; 1025 x 1025 is 100 MB)
  AnnTableEos(AnnEos eos, int nodes_rho, int nodes_E);

  const AnnEos& ann() const { return eos_; }
  int nodes_rho() const { return nr_; }
  int nodes_E() const { return ne_; }
  bool inside(double rho, double E) const { return eos_.inside(rho, E); }

  EosState evaluate(double rho, double E, EosDerivatives* d = nullptr) const;
  // As AnnEos::evaluate; returns how many states were outside the training box.
  long evaluate(std::span<const double> rho, std::span<const double> E, const EosBatchOut& out) const;

  // The largest |table - net| of P, T and K at the centre and the four quarter points of every cell, each
  // relative to that output's range over those points.
  std::array<double, 3> max_error() const;

 private:
  // P, T, K at an inside state; at the nearest state of the box (the identity inside it)
  void interpolate(double rho, double E, double& P, double& T, double& K) const;
  void interpolate_clamped(double rho, double E, double& P, double& T, double& K) const;
  AnnEos eos_;
  int nr_, ne_;
  double rho0_, E0_, inv_drho_, inv_dE_;  // first node, 1 / node spacing
  std::vector<double> node_;              // per node (row-major over rho, E): P, T, K, their d/t, d/ds, d2/dtds
};

}  // namespace annsph::eos
