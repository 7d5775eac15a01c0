#pragma once

// FHRR phasor encoding (docs/method.md §2): S = exp(i (Theta^T s + b)), Theta ~ N(0, 1)^{n x D},
// with an optional fixed phase offset b ~ U[0, 2 pi). A complex hypervector is kept as its real
// features [cos(phi) | sin(phi)] (1 x 2D), because then Re(S . conj(W)) = [cos | sin] . [Re W | Im
// W] and every similarity of a minibatch is one real matrix product (docs/method.md §5).

#include <span>

#include "hdrl/hdc/types.hpp"
#include "hdrl/rng.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {

class PhasorEncoder {
 public:
  // obs_scale (empty, one value for every input, or one value per input) scales the observation
  // before encoding, which is the same as scaling the rows of Theta: it sets the kernel's
  // bandwidth per dimension. One value lets a single setting serve observations of any size.
  PhasorEncoder(int input_size, int dim, bool bias_phase, std::span<const double> obs_scale,
                Pcg64& rng);

  int input_size() const { return static_cast<int>(theta_.rows()); }
  int dim() const { return static_cast<int>(theta_.cols()); }

  // states: B x n. features: resized to B x 2D, row b = [cos(phi_b) | sin(phi_b)]. A batch of
  // one-hots, thermometers (v in the first k entries, 0 after) or zeros costs one row of D phases
  // per state, not n of them.
  void encode(const Eigen::Ref<const RowMatrix>& states, RowMatrix& features) const;

  const RowMatrix& theta() const { return theta_; }  // n x D, obs_scale folded in
  const Eigen::RowVectorXf& bias() const { return bias_; }

  // Theta and b; load() requires the sizes this encoder was made with.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  // phases = states Theta when every row is zero, a one-hot or a thermometer (below); false,
  // phases partly written, when a row is none of them.
  bool encode_sparse_rows(const Eigen::Ref<const RowMatrix>& states,
                          Eigen::Ref<RowMatrix> phases) const;
  // Row j: the sum of Theta's rows 0 to j, computed on first use (n x D more, for a thermometer).
  const RowMatrix& theta_row_sums() const;

  RowMatrix theta_;
  Eigen::RowVectorXf bias_;
  mutable RowMatrix phases_;  // scratch, kept to avoid an allocation per call
  mutable RowMatrix theta_row_sums_;
};

}  // namespace hdrl
