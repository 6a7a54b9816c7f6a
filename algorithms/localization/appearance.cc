#include "algorithms/localization/appearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {

DfcComputer::DfcComputer(int width, int height)
    : w_(width),
      h_(height),
      cos_m_(static_cast<size_t>(kDfcPan) * width),
      sin_m_(static_cast<size_t>(kDfcPan) * width),
      cos_n_(static_cast<size_t>(kDfcTilt) * height),
      sin_n_(static_cast<size_t>(kDfcTilt) * height),
      row_a_(static_cast<size_t>(kDfcPan) * height),
      row_b_(static_cast<size_t>(kDfcPan) * height) {
  for (int m = 0; m < kDfcPan; ++m) {
    for (int i = 0; i < w_; ++i) {
      const double phi = 2.0 * M_PI * i / w_ - M_PI;
      cos_m_[static_cast<size_t>(m * w_ + i)] = std::cos(m * phi);
      sin_m_[static_cast<size_t>(m * w_ + i)] = std::sin(m * phi);
    }
  }
  for (int n = 0; n < kDfcTilt; ++n) {
    for (int j = 0; j < h_; ++j) {
      // Row 0 is the top of the image: the highest tilt.
      const double psi = h_ > 1 ? M_PI / 2 - M_PI * j / (h_ - 1) : 0.0;
      cos_n_[static_cast<size_t>(n * h_ + j)] = std::cos(2.0 * n * psi);
      sin_n_[static_cast<size_t>(n * h_ + j)] = std::sin(2.0 * n * psi);
    }
  }
}

bool DfcComputer::Compute(std::span<const uint8_t> gray, int width, int height, Dfc* out) {
  if (width != w_ || height != h_ || gray.size() != static_cast<size_t>(w_) * h_) return false;
  for (int j = 0; j < h_; ++j) {
    const uint8_t* row = gray.data() + static_cast<size_t>(j) * w_;
    for (int m = 0; m < kDfcPan; ++m) {
      const double* cm = cos_m_.data() + static_cast<size_t>(m) * w_;
      const double* sm = sin_m_.data() + static_cast<size_t>(m) * w_;
      double a = 0.0, b = 0.0;
      for (int i = 0; i < w_; ++i) {
        a += row[i] * cm[i];
        b += row[i] * sm[i];
      }
      row_a_[static_cast<size_t>(m * h_ + j)] = a;
      row_b_[static_cast<size_t>(m * h_ + j)] = b;
    }
  }
  const double scale = 1.0 / (static_cast<double>(w_) * h_);
  for (int m = 0; m < kDfcPan; ++m) {
    for (int n = 0; n < kDfcTilt; ++n) {
      double a = 0, b = 0, c = 0, d = 0;
      for (int j = 0; j < h_; ++j) {
        const double ra = row_a_[static_cast<size_t>(m * h_ + j)];
        const double rb = row_b_[static_cast<size_t>(m * h_ + j)];
        const double cn = cos_n_[static_cast<size_t>(n * h_ + j)];
        const double sn = sin_n_[static_cast<size_t>(n * h_ + j)];
        a += ra * cn;
        b += rb * cn;
        c += ra * sn;
        d += rb * sn;
      }
      out->coeff[static_cast<size_t>(m)][static_cast<size_t>(n)] = {a * scale, b * scale, c * scale,
                                                                    d * scale};
    }
  }
  return true;
}

AppearanceDescriptor Describe(const Dfc& dfc) {
  AppearanceDescriptor out{};
  for (int m = 0; m < kDescriptorHarmonics; ++m) {
    for (int n = 0; n < kDescriptorHarmonics; ++n) {
      const auto& k = dfc.coeff[static_cast<size_t>(m)][static_cast<size_t>(n)];
      out[static_cast<size_t>(m * kDescriptorHarmonics + n)] =
          std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2] + k[3] * k[3]);
    }
  }
  return out;
}

double DescriptorDistance(const AppearanceDescriptor& a, const AppearanceDescriptor& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

double HarmonicShift(double a, double b, double a2, double b2, int m) {
  const double den = a * a + b * b;  // errata F.4 line 7: one descriptor's a^2 + b^2
  if (den <= 0.0 || m <= 0) return 0.0;
  const double s = (a * b2 - a2 * b) / den;
  const double c = (a * a2 + b * b2) / den;
  return std::atan2(s, c) / m;
}

namespace {

// Sum over n of the harmonic-m rotation as one complex number (its angle is m * shift).
double SummedAngle(const Dfc& r, const Dfc& q, int m, int n_lo, int n_hi) {
  double re = 0.0, im = 0.0;
  for (int n = std::max(0, n_lo); n <= std::min(kDfcTilt - 1, n_hi); ++n) {
    const auto& k = r.coeff[static_cast<size_t>(m)][static_cast<size_t>(n)];
    const auto& k2 = q.coeff[static_cast<size_t>(m)][static_cast<size_t>(n)];
    // (a, b) and (c, d) pairs both rotate by m * shift (eq. 4.9).
    re += k[0] * k2[0] + k[1] * k2[1] + k[2] * k2[2] + k[3] * k2[3];
    im += k[0] * k2[1] - k2[0] * k[1] + k[2] * k2[3] - k2[2] * k[3];
  }
  return std::atan2(im, re);
}

}  // namespace

double HeadingDifference(const Dfc& reference, const Dfc& current, int m, int n_lo, int n_hi) {
  m = std::clamp(m, 1, kDfcPan - 1);
  // The coefficients' angle grows with pan; a turn of +delta shifts the scene to phi - delta.
  const double coarse = -SummedAngle(reference, current, 1, 0, n_hi);
  if (m == 1) return WrapAngle(coarse);
  const double fine = -SummedAngle(reference, current, m, n_lo, n_hi) / m;
  const double period = 2.0 * M_PI / m;
  const double k = std::round((coarse - fine) / period);
  return WrapAngle(fine + k * period);
}

namespace {

double Weight(double d) { return 1.0 / ((d + 1e-9) * (d + 1e-9)); }

}  // namespace

InterpolationResult LocalInterpolation(std::span<const AppearanceNode> nodes,
                                       const AppearanceDescriptor& current, double tau_i) {
  InterpolationResult out;
  if (nodes.empty()) return out;
  // d_i and k*.
  double d_min = std::numeric_limits<double>::infinity();
  constexpr size_t kMax = 4096;
  const size_t n = std::min(nodes.size(), kMax);
  std::array<double, kMax> d{};
  for (size_t i = 0; i < n; ++i) {
    d[i] = DescriptorDistance(nodes[i].descriptor, current);
    if (d[i] < d_min) {
      d_min = d[i];
      out.best_node = static_cast<int>(i);
    }
  }
  // tau_d (eq. 4.2): the largest nearest-neighbour spacing of the nodes.
  double tau_d = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      nearest = std::min(nearest, std::hypot(nodes[i].pose.x_m - nodes[j].pose.x_m,
                                             nodes[i].pose.y_m - nodes[j].pose.y_m));
    }
    if (std::isfinite(nearest)) tau_d = std::max(tau_d, nearest);
  }
  tau_d = std::max(tau_d * 1.01, 1e-6);  // include neighbours at exactly the spacing
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    if ((d[i] - d_min) / (d[i] + d_min + 1e-300) >= tau_i) continue;  // eq. 4.1, errata
    ++out.candidates;
    double sw = 0.0, sx = 0.0, sy = 0.0;
    for (size_t j = 0; j < n; ++j) {
      if (std::hypot(nodes[i].pose.x_m - nodes[j].pose.x_m,
                     nodes[i].pose.y_m - nodes[j].pose.y_m) >= tau_d) {
        continue;
      }
      const double w = Weight(d[j]);
      sw += w;
      sx += w * nodes[j].pose.x_m;
      sy += w * nodes[j].pose.y_m;
    }
    if (sw <= 0.0) continue;
    const double cx = sx / sw, cy = sy / sw;
    double cost = 0.0;  // eq. 4.5
    for (size_t j = 0; j < n; ++j) {
      const double dx = nodes[j].pose.x_m - cx, dy = nodes[j].pose.y_m - cy;
      if (std::hypot(nodes[i].pose.x_m - nodes[j].pose.x_m,
                     nodes[i].pose.y_m - nodes[j].pose.y_m) >= tau_d) {
        continue;
      }
      cost += Weight(d[j]) / sw * (dx * dx + dy * dy);
    }
    if (cost < best_cost) {
      best_cost = cost;
      out.x_m = cx;
      out.y_m = cy;
      out.ok = true;
    }
  }
  return out;
}

InterpolationResult CompleteInterpolation(std::span<const AppearanceNode> nodes,
                                          const AppearanceDescriptor& current) {
  InterpolationResult out;
  double sw = 0.0, sx = 0.0, sy = 0.0, d_min = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < nodes.size(); ++i) {
    const double d = DescriptorDistance(nodes[i].descriptor, current);
    if (d < d_min) {
      d_min = d;
      out.best_node = static_cast<int>(i);
    }
    const double w = Weight(d);
    sw += w;
    sx += w * nodes[i].pose.x_m;
    sy += w * nodes[i].pose.y_m;
  }
  if (sw <= 0.0) return out;
  out.x_m = sx / sw;
  out.y_m = sy / sw;
  out.candidates = static_cast<int>(nodes.size());
  out.ok = true;
  return out;
}

}  // namespace toponav::algorithms
