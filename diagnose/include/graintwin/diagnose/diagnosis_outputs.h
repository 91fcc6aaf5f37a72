// What a finished diagnosis leaves in DIAG_DIR (docs/diagnose.md):
//   material.toml   MODEL with the named effect(s) added and calibrated (nothing added when
//                   the verdict is "no missing effect": the model's own calibration)
//   diagnosis.json  the verdict, the named effect(s) with strength and interval, every round's
//                   adequacy test and signature, every candidate's score and fitted strength,
//                   the gap before and after, the simulations
//   report.html     per recording the twin before and after (each observable's residual and
//                   the total gap), the signature, the candidates' scores
// Each written atomically by the command.
#pragma once

#include <string>

#include "graintwin/diagnose/diagnosis.h"

namespace graintwin::diagnose {

// The final material's text with a header saying what the diagnosis added (read from
// DIAG_DIR/<result.final_material>).
std::string diagnosisMaterialToml(const DiagnosisResult& result, const std::string& directory);

std::string diagnosisJson(const DiagnosisSpec& spec, const DiagnosisResult& result);

// `directory`: DIAG_DIR, where the twins' report.html are read for their overlay figures.
std::string diagnosisReportHtml(const DiagnosisSpec& spec, const DiagnosisResult& result,
                                const std::string& directory);

// The gap's fall, 1 - after / before (0 when there was no gap).
double gapShrink(const DiagnosisResult& result);

}  // namespace graintwin::diagnose
