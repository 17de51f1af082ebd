#include "clutterplan/planning/action.hpp"

namespace clutterplan {

PredictionCounts& PredictionCounts::operator+=(const PredictionCounts& other) {
  predictions += other.predictions;
  fallbacks += other.fallbacks;
  for (const auto& [why, n] : other.fallbackReasons) fallbackReasons[why] += n;
  bounded += other.bounded;
  refined += other.refined;
  return *this;
}

}  // namespace clutterplan
