#include "report_fixture.h"

#include <array>
#include <cmath>

#include "graintwin/compare/observables_io.h"
#include "graintwin/compare/replicate_comparison.h"
#include "graintwin/core/discharge_analysis.h"
#include "graintwin/core/units.h"
#include "platform_signal.h"

namespace graintwin::compare::test {
namespace {

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

void be32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out += static_cast<char>((v >> s) & 0xff);
}

void chunk(std::string& png, const char* type, const std::string& data) {
  be32(png, static_cast<std::uint32_t>(data.size()));
  const std::string typed = std::string(type, 4) + data;
  png += typed;
  be32(png, crc32(typed));
}

// zlib stream of stored (uncompressed) deflate blocks.
std::string zlibStored(const std::string& raw) {
  std::string z = "\x78\x01";
  size_t pos = 0;
  do {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    z += static_cast<char>(pos + n == raw.size() ? 1 : 0);
    z += static_cast<char>(n & 0xff);
    z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xff);
    z += static_cast<char>((~n >> 8) & 0xff);
    z += raw.substr(pos, n);
    pos += n;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  be32(z, (b << 16) | a);
  return z;
}

PileProfile cone(double H, double a_left, double a_right) {
  PileProfile p;
  for (int k = -150; k <= 150; ++k) {
    const double x = k * units::mm;
    const double h = x < 0 ? H + x * std::tan(a_left) : H - x * std::tan(a_right);
    p.x.push_back(x);
    p.h.push_back(std::max(0.0, h));
  }
  return p;
}

ImageSequence images(double release, int pile_rows) {
  ImageSequence s;
  s.release_time = release;
  for (int k = 0; k < 3; ++k)
    s.frames.push_back({release + 0.5 * k, trianglePng(96, 64, pile_rows + 6 * k), "",
                        "frame " + std::to_string(k)});
  return s;
}

Observables side(const std::string& label, double angle_left, double angle_right, double density,
                 double flow, double gate, double noise) {
  Observables o;
  o.label = label;
  o.pile =
      pileDataFromProfile(cone(50 * units::mm, angle_left * units::deg, angle_right * units::deg));
  o.pile->bulk_density = Quantity{density, 8.0};
  o.pile->column_failed = true;
  o.pile->profile_height_uncertainty = 0.2 * units::mm;
  Platform rig;
  rig.flow = flow;
  rig.gate = gate;
  rig.noise = noise;
  signals::DischargeSettings ds;
  ds.gate_open_time = gate;
  o.hopper = hopperDataFromDischarge(
      signals::analyseDischarge(rig.signal(gate - 0.5, gate + 3.0, 1e-3, 3), ds));
  o.hopper->drained_angle = Quantity{(angle_left + 6) * units::deg, 0.4 * units::deg};
  o.hopper->drop_height = rig.drop;
  return o;
}

}  // namespace

std::string trianglePng(int width, int height, int pile_rows) {
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter: none
    for (int x = 0; x < width; ++x) {
      const int from_base = height - 1 - y, half = width / 2;
      const bool pile = from_base < pile_rows - std::abs(x - half) * pile_rows / half;
      const std::array<unsigned char, 3> rgb = pile ? std::array<unsigned char, 3>{194, 160, 96}
                                                    : std::array<unsigned char, 3>{60, 60, 64};
      raw.append(reinterpret_cast<const char*>(rgb.data()), 3);
    }
  }
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  be32(ihdr, static_cast<std::uint32_t>(width));
  be32(ihdr, static_cast<std::uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bit, RGB, deflate, no filter, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", zlibStored(raw));
  chunk(png, "IEND", "");
  return png;
}

Comparison sampleComparison() {
  Observables e = side("experiment", 31, 30, 1520, 0.5, 0.0, 0.02);
  e.provenance = {kHostileText,
                  "synthetic recording (simulator + renderer)",
                  "0.1.0",
                  {{"manifest.toml", std::string(64, 'a')}},
                  {{"fill_height_mm", "120"}}};
  e.images = images(0.0, 12);
  Observables s = side("simulation", 32, 31.5, 1500, 0.48, 0.0, 0.0);
  s.provenance = {"run/", "simulation (particles)", "0.1.0", {}, {{"mu_r", "0.3"}}};
  s.images = images(1.0, 13);
  Observables r = s;
  r.label = "simulation (rendered)";
  r.pile = pileDataFromProfile(cone(49.6 * units::mm, 32.3 * units::deg, 31.8 * units::deg));
  CompareSettings settings;
  settings.title = "sample & <comparison>";
  return compareObservables(e, s, settings, r);
}

Comparison sampleReplicateComparison() {
  Observables e = side("experiment", 31, 30, 1520, 0.5, 0.0, 0.02);
  e.provenance = {"recording/", "lab recording", "0.1.0", {}, {{"fill_height_mm", "120"}}};
  e.images = images(0.0, 12);
  std::vector<Observables> replicates;
  const double angles[] = {30.5, 32, 33.5}, heights[] = {47, 50, 53}, flows[] = {0.47, 0.5, 0.53};
  for (int k = 0; k < 3; ++k) {
    Observables s = side("simulation", angles[k], angles[k] - 0.5, 1500, flows[k], 0.0, 0.0);
    s.pile->profile =
        cone(heights[k] * units::mm, angles[k] * units::deg, (angles[k] - 0.5) * units::deg);
    s.provenance = {"run/",
                    "simulation (rendered + vision)",
                    "0.1.0",
                    {},
                    {{"override", "rig:run.seed=1"}, {"override", "material:mu_s=0.3"}}};
    if (k == 0) s.images = images(1.0, 13);
    replicates.push_back(s);
  }
  CompareSettings settings;
  settings.title = "replicates";
  return compareReplicates(e, replicates, settings);
}

}  // namespace graintwin::compare::test
