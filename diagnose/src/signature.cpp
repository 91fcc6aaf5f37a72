#include "graintwin/diagnose/signature.h"

#include <cmath>
#include <sstream>

namespace graintwin::diagnose {

namespace {

constexpr const char* kBelowPrefix = "pile_below.";

struct KeyQuantity {
  const char* key;
  Quantity quantity;
  const char* place;  // where it sits, in words
};

constexpr KeyQuantity kKeys[] = {
    {"angle_left_difference_deg", Quantity::flank_angle, "left flank angle"},
    {"angle_right_difference_deg", Quantity::flank_angle, "right flank angle"},
    {"pile_height_error_rel", Quantity::pile_height, "pile height (the cap)"},
    {"bulk_density_error_rel", Quantity::bulk_density, "bulk density"},
    {"column_failed_mismatch", Quantity::column_failed, "column collapse (1 = fell)"},
    {"mass_flow_rate_error_rel", Quantity::flow_rate, "mass flow rate (the curve's plateau)"},
    {"discharge_time_error_rel", Quantity::discharge_time, "discharge time (the curve's rise)"},
    {"discharged_mass_error_rel", Quantity::discharged_mass, "discharged mass (the curve's tail)"},
    {"arrival_time_offset_s", Quantity::arrival_time, "arrival of the first grains"},
    {"drained_angle_difference_deg", Quantity::drained_angle, "drained angle (the crater)"},
};

const KeyQuantity* entryOf(const std::string& observable) {
  std::string key = observable;
  if (key.rfind(kBelowPrefix, 0) == 0) key = key.substr(std::string(kBelowPrefix).size());
  for (const auto& k : kKeys)
    if (key == k.key) return &k;
  return nullptr;
}

std::string itemText(const Residual& r, const KeyQuantity& k, int sign) {
  std::ostringstream s;
  s.precision(3);
  s << r.recording << ": the ";
  if (r.observable.rfind(kBelowPrefix, 0) == 0) s << "pile below the hopper's ";
  s << k.place << " is ";
  if (sign == 0) {
    s << "within the noise (" << r.z << " sigma)";
    return s.str();
  }
  if (r.unit == "-")
    s << r.simulation << " in the simulation, " << r.experiment << " recorded";
  else
    s << std::abs(r.simulation - r.experiment) << " " << r.unit
      << (sign > 0 ? " too high" : " too low");
  s << " (" << std::abs(r.z) << " sigma; simulated " << r.simulation << ", recorded "
    << r.experiment << " " << r.unit << ")";
  return s.str();
}

}  // namespace

std::optional<Quantity> quantityOf(const std::string& observable) {
  const KeyQuantity* k = entryOf(observable);
  if (!k) return std::nullopt;
  return k->quantity;
}

const char* quantityName(Quantity q) {
  switch (q) {
    case Quantity::flank_angle:
      return "flank angle";
    case Quantity::pile_height:
      return "pile height";
    case Quantity::bulk_density:
      return "bulk density";
    case Quantity::column_failed:
      return "column collapse";
    case Quantity::flow_rate:
      return "mass flow rate";
    case Quantity::discharge_time:
      return "discharge time";
    case Quantity::discharged_mass:
      return "discharged mass";
    case Quantity::arrival_time:
      return "arrival time";
    case Quantity::drained_angle:
      return "drained angle";
  }
  return "";
}

const char* quantityRig(Quantity q) {
  switch (q) {
    case Quantity::flank_angle:
    case Quantity::pile_height:
    case Quantity::bulk_density:
    case Quantity::column_failed:
      return "slump";
    default:
      return "hopper";
  }
}

Signature residualSignature(const std::vector<Residual>& residuals, double threshold) {
  Signature sig;
  sig.threshold = threshold;
  std::ostringstream words;
  for (const auto& r : residuals) {
    const KeyQuantity* k = entryOf(r.observable);
    if (!k) continue;
    const int sign = std::abs(r.z) > threshold ? (r.z > 0 ? 1 : -1) : 0;
    SignatureItem item{r, k->quantity, sign, itemText(r, *k, sign)};
    if (sign != 0) words << (words.tellp() > 0 ? "; " : "") << item.text;
    sig.items.push_back(item);
  }
  sig.text = words.tellp() > 0 ? words.str()
                               : "nowhere: every observable is within " +
                                     std::to_string(static_cast<int>(threshold)) + " sigma";
  return sig;
}

}  // namespace graintwin::diagnose
