#pragma once
// Argument validation shared by the analysis library: every check throws std::invalid_argument
// with a message that names the argument and its allowed range, so callers see what was wrong.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace grainflow::analysis::detail {

/// Throws unless dimension ∈ {2, 3}.
inline void require_dimension(int dimension, const char* name = "dimension") {
  if (dimension != 2 && dimension != 3) {
    throw std::invalid_argument(std::string(name) + " must be 2 or 3, got " + std::to_string(dimension));
  }
}

/// Throws unless lower ≤ value ≤ upper (closed interval) and value is finite.
inline void require_closed(double value, double lower, double upper, const char* name) {
  if (!(value >= lower && value <= upper)) {
    throw std::invalid_argument(std::string(name) + " must lie in [" + std::to_string(lower) + ", " +
                                std::to_string(upper) + "], got " + std::to_string(value));
  }
}

/// Throws unless lower ≤ value < upper.
inline void require_half_open(double value, double lower, double upper, const char* name) {
  if (!(value >= lower && value < upper)) {
    throw std::invalid_argument(std::string(name) + " must lie in [" + std::to_string(lower) + ", " +
                                std::to_string(upper) + "), got " + std::to_string(value));
  }
}

/// Throws unless value > 0 and finite.
inline void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " + std::to_string(value));
  }
}

/// Throws unless value ≥ 0 and finite.
inline void require_non_negative(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(name) + " must be finite and >= 0, got " + std::to_string(value));
  }
}

/// Throws unless two sequences have the same length.
inline void require_same_size(std::size_t a, std::size_t b, const char* name_a, const char* name_b) {
  if (a != b) {
    throw std::invalid_argument(std::string(name_a) + " and " + name_b + " must have the same length, got " +
                                std::to_string(a) + " and " + std::to_string(b));
  }
}

/// Throws unless size ≥ minimum.
inline void require_min_size(std::size_t size, std::size_t minimum, const char* name) {
  if (size < minimum) {
    throw std::invalid_argument(std::string(name) + " must have at least " + std::to_string(minimum) +
                                " entries, got " + std::to_string(size));
  }
}

}  // namespace grainflow::analysis::detail
