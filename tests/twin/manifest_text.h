// A slump manifest for the twin's tests: the required tables with `rig` (the [rig] table's
// body and its sub-tables) and `tail` (more tables: [camera] ...) as given.
#pragma once

#include <string>

inline std::string slumpManifestText(const std::string& rig, const std::string& tail = "") {
  return "schema_version = 1\n[experiment]\nid = \"t\"\ndate = \"2026-12-14\"\n[rig]\n"
         "type = \"slump\"\n" +
         rig + "[material]\nname = \"coal\"\n" + tail;
}
