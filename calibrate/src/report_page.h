// Private to calibrate/: the opening of a campaign's report.html (calibration or sensitivity):
// one self-contained page, its style, the heading, the material and the recordings.
#pragma once

#include <string>

#include "graintwin/calibrate/campaign_spec.h"
#include "graintwin/compare/html_text.h"

namespace graintwin::calibrate::detail {

// Up to the recordings' list inside an open <p> (the caller goes on with "<br>..." and "</p>").
inline std::string reportPageHead(const std::string& title, const std::string& heading,
                                  const std::string& material_label, const CampaignSpec& spec,
                                  const std::string& extra_css = "") {
  std::string s =
      "<!DOCTYPE html><html><head><meta charset='utf-8'><title>" + compare::htmlEscape(title) +
      "</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-"
      "collapse:collapse}td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}"
      ".verdict{background:#fff3cd;padding:6px}.ok{background:#e6f4ea;padding:6px}" +
      extra_css + "</style></head><body><h1>" + compare::htmlEscape(heading) + "</h1><p>" +
      compare::htmlEscape(material_label) + ": " + compare::htmlEscape(spec.material) +
      "<br>Recordings:";
  for (const auto& rec : spec.recordings) s += " " + compare::htmlEscape(rec);
  return s;
}

}  // namespace graintwin::calibrate::detail
