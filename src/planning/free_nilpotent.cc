#include "tactus/planning/free_nilpotent.h"

#include <cmath>

#include <Eigen/Dense>

#include "tactus/core/error.h"

namespace tactus::planning {

FreeNilpotentAlgebra::FreeNilpotentAlgebra(const PhilipHallBasis& basis)
    : basis_(basis), m_(basis.num_generators()), k_(basis.max_length()) {
  if (k_ > 6) throw InvalidArgument("FreeNilpotentAlgebra: order " + std::to_string(k_) + " > 6");
  offset_.assign(static_cast<std::size_t>(k_ + 2), 0);
  power_.assign(static_cast<std::size_t>(k_ + 1), 1);
  for (int len = 1; len <= k_; ++len)
    power_[static_cast<std::size_t>(len)] = power_[static_cast<std::size_t>(len - 1)] * m_;
  for (int len = 0; len <= k_; ++len)
    offset_[static_cast<std::size_t>(len + 1)] =
        offset_[static_cast<std::size_t>(len)] + power_[static_cast<std::size_t>(len)];
  const int n_words = offset_[static_cast<std::size_t>(k_ + 1)];
  if (n_words > 4096)
    throw InvalidArgument("FreeNilpotentAlgebra: " + std::to_string(n_words) +
                          " associative words for m = " + std::to_string(m_) +
                          ", k = " + std::to_string(k_) + " (limit 4096)");

  // Expansions: g_i is the one-letter word i; [A, B] = AB − BA.
  const int s = basis_.size();
  expansion_.setZero(n_words, s);
  for (int j = 0; j < s; ++j) {
    if (basis_.right(j) < 0) {
      expansion_(offset_[1] + basis_.word(j).generator(), j) = 1.0;
    } else {
      const Eigen::VectorXd a = expansion_.col(basis_.left(j));
      const Eigen::VectorXd b = expansion_.col(basis_.right(j));
      expansion_.col(j) = Multiply(a, b) - Multiply(b, a);
    }
  }
  coords_of_ = expansion_.completeOrthogonalDecomposition().pseudoInverse();

  ad_.resize(static_cast<std::size_t>(s));
  for (int i = 0; i < s; ++i) {
    Eigen::MatrixXd ad = Eigen::MatrixXd::Zero(s, s);
    for (int j = 0; j < s; ++j) {
      const Eigen::VectorXd a = expansion_.col(i);
      const Eigen::VectorXd b = expansion_.col(j);
      ad.col(j) = LieCoords(Multiply(a, b) - Multiply(b, a));
    }
    // Structure constants of the free Lie algebra in a Hall basis are
    // integers; rounding removes the least-squares noise (and checks it).
    for (Eigen::Index r = 0; r < s; ++r) {
      for (Eigen::Index c = 0; c < s; ++c) {
        const double rounded = std::round(ad(r, c));
        if (std::abs(ad(r, c) - rounded) > 1e-9)
          throw Error("FreeNilpotentAlgebra: non-integer structure constant " +
                      std::to_string(ad(r, c)));
        ad(r, c) = rounded;
      }
    }
    ad_[static_cast<std::size_t>(i)] = ad;
  }
}

Eigen::VectorXd FreeNilpotentAlgebra::Multiply(const Eigen::VectorXd& a,
                                               const Eigen::VectorXd& b) const {
  Eigen::VectorXd c;
  MultiplyInto(a, b, c);
  return c;
}

void FreeNilpotentAlgebra::MultiplyInto(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                        Eigen::VectorXd& c) const {
  // By blocks of word lengths (lp, lq) with lp + lq ≤ k: the word p·q of
  // the rank_p-th word of length lp and the rank_q-th of length lq is the
  // (rank_p · m^lq + rank_q)-th of length lp + lq, so each pair of blocks is
  // an outer product and the truncated pairs are never visited. Each entry
  // of c sums its terms in order of p, as a loop over all pairs would.
  c.setZero(a.size());
  for (int lp = 0; lp <= k_; ++lp) {
    const int p0 = offset_[static_cast<std::size_t>(lp)];
    const int np = power_[static_cast<std::size_t>(lp)];
    for (int lq = 0; lp + lq <= k_; ++lq) {
      const int q0 = offset_[static_cast<std::size_t>(lq)];
      const int nq = power_[static_cast<std::size_t>(lq)];
      const int r0 = offset_[static_cast<std::size_t>(lp + lq)];
      for (int ip = 0; ip < np; ++ip) {
        const double ap = a[p0 + ip];
        if (ap == 0.0) continue;
        c.segment(r0 + ip * nq, nq) += ap * b.segment(q0, nq);
      }
    }
  }
}

Eigen::VectorXd FreeNilpotentAlgebra::Exp(const Eigen::VectorXd& a, int min_length) const {
  // 1 + a (a has no constant term), then the higher powers; aⁿ has no word
  // shorter than n · min_length: zero once that passes k.
  Eigen::VectorXd result = a;
  result[0] += 1.0;
  Eigen::VectorXd term = a, next;
  for (int n = 2; n * min_length <= k_; ++n) {
    MultiplyInto(term, a, next);
    term = next / static_cast<double>(n);
    result += term;
  }
  return result;
}

Eigen::VectorXd FreeNilpotentAlgebra::Log(const Eigen::VectorXd& g) const {
  const Eigen::VectorXd x = g - Eigen::VectorXd::Unit(g.size(), 0);
  Eigen::VectorXd result = Eigen::VectorXd::Zero(g.size());
  Eigen::VectorXd power = x, next;
  for (int n = 1; n <= k_; ++n) {
    result += ((n % 2 == 1) ? 1.0 : -1.0) / static_cast<double>(n) * power;
    if (n == k_) break;  // x^(k+1) is truncated to zero
    MultiplyInto(power, x, next);
    power.swap(next);
  }
  return result;
}

Eigen::VectorXd FreeNilpotentAlgebra::LieCoords(const Eigen::VectorXd& a) const {
  return coords_of_ * a;
}

Eigen::VectorXd FreeNilpotentAlgebra::ExpandCoords(const Eigen::VectorXd& coords) const {
  return expansion_ * coords;
}

Eigen::VectorXd FreeNilpotentAlgebra::Bracket(const Eigen::VectorXd& x,
                                              const Eigen::VectorXd& y) const {
  const Eigen::VectorXd a = ExpandCoords(x);
  const Eigen::VectorXd b = ExpandCoords(y);
  return LieCoords(Multiply(a, b) - Multiply(b, a));
}

Eigen::MatrixXd FreeNilpotentAlgebra::ExpAd(int i, double t) const {
  const int s = dim();
  const Eigen::MatrixXd a = t * Ad(i);
  Eigen::MatrixXd result = Eigen::MatrixXd::Identity(s, s);
  Eigen::MatrixXd term = result;
  for (int n = 1; n < k_; ++n) {
    term = term * a / static_cast<double>(n);
    result += term;
  }
  return result;
}

Eigen::MatrixXd FreeNilpotentAlgebra::P(const Eigen::VectorXd& h) const {
  const int s = dim();
  if (h.size() != s)
    throw InvalidArgument("FreeNilpotentAlgebra::P: h has " + std::to_string(h.size()) +
                          " coordinates, expected " + std::to_string(s));
  Eigen::MatrixXd p(s, s);
  Eigen::MatrixXd chain = Eigen::MatrixXd::Identity(s, s);  // e^{-ad h1B1} ⋯ e^{-ad h_{j-1}B_{j-1}}
  for (int j = 0; j < s; ++j) {
    p.col(j) = chain.col(j);
    if (h[j] != 0.0) chain = chain * ExpAd(j, -h[j]);
  }
  return p;
}

Eigen::VectorXd FreeNilpotentAlgebra::BackwardRate(const Eigen::VectorXd& h,
                                                   const Eigen::VectorXd& v) const {
  if (v.size() != dim())
    throw InvalidArgument("FreeNilpotentAlgebra::BackwardRate: v has " + std::to_string(v.size()) +
                          " entries, expected " + std::to_string(dim()));
  // P is unit lower triangular: column j only reaches rows of longer (later) elements.
  return P(h).triangularView<Eigen::UnitLower>().solve(v);
}

Eigen::VectorXd FreeNilpotentAlgebra::LogOfProduct(const Eigen::VectorXd& coords,
                                                   const std::vector<int>& order) const {
  Eigen::VectorXd g = Eigen::VectorXd::Unit(expansion_.rows(), 0), next;
  bool identity = true;  // g = 1 times the first factor is the factor
  for (int j : order) {
    if (coords[j] == 0.0) continue;
    if (identity) {
      g = Exp(coords[j] * expansion_.col(j), basis_.length(j));
      identity = false;
      continue;
    }
    MultiplyInto(g, Exp(coords[j] * expansion_.col(j), basis_.length(j)), next);
    g.swap(next);
  }
  return LieCoords(Log(g));
}

Eigen::VectorXd FreeNilpotentAlgebra::SolveForward(const Eigen::VectorXd& target_log,
                                                   const std::vector<int>& order) const {
  // log(e^{c_1B_1}⋯e^{c_sB_s}) has B_j-coordinate c_j + (a polynomial in the
  // c of shorter elements), so correcting one length at a time is exact.
  // Length 1 needs no correction (its coordinates are the sums of the
  // factors'), so the rounds start at 2.
  Eigen::VectorXd c = target_log;
  for (int len = 2; len <= k_; ++len) {
    const Eigen::VectorXd current = LogOfProduct(c, order);
    for (int j = 0; j < dim(); ++j)
      if (basis_.length(j) == len) c[j] += target_log[j] - current[j];
  }
  return c;
}

Eigen::VectorXd FreeNilpotentAlgebra::ForwardFromBackward(const Eigen::VectorXd& h) const {
  const int s = dim();
  if (h.size() != s)
    throw InvalidArgument("ForwardFromBackward: h has " + std::to_string(h.size()) +
                          " coordinates, expected " + std::to_string(s));
  std::vector<int> backward(static_cast<std::size_t>(s)), forward(static_cast<std::size_t>(s));
  for (int j = 0; j < s; ++j) {
    forward[static_cast<std::size_t>(j)] = j;
    backward[static_cast<std::size_t>(j)] = s - 1 - j;
  }
  return SolveForward(LogOfProduct(h, backward), forward);
}

Eigen::VectorXd FreeNilpotentAlgebra::BackwardOfExp(const Eigen::VectorXd& v) const {
  const int s = dim();
  if (v.size() != s)
    throw InvalidArgument("BackwardOfExp: v has " + std::to_string(v.size()) +
                          " coordinates, expected " + std::to_string(s));
  std::vector<int> backward(static_cast<std::size_t>(s));
  for (int j = 0; j < s; ++j) backward[static_cast<std::size_t>(j)] = s - 1 - j;
  return SolveForward(v, backward);
}

Eigen::VectorXd FreeNilpotentAlgebra::ForwardOfExp(const Eigen::VectorXd& v) const {
  const int s = dim();
  if (v.size() != s)
    throw InvalidArgument("ForwardOfExp: v has " + std::to_string(v.size()) +
                          " coordinates, expected " + std::to_string(s));
  std::vector<int> forward(static_cast<std::size_t>(s));
  for (int j = 0; j < s; ++j) forward[static_cast<std::size_t>(j)] = j;
  return SolveForward(v, forward);
}

}  // namespace tactus::planning
