// Fingerprints of a case's full resolved input (SHA-256, 64 hex digits), recorded beside
// every result (results.h5, summary.json, each sweep case) so that a resumed sweep reuses
// a recorded case only when nothing it was computed from has changed (docs/output.md,
// "Fingerprints"). What is hashed:
//  - the program: version and git commit (core/version.hpp), so a new build recomputes;
//  - the case file's YAML, as parsed, keys sorted, without `title` and `output` (they
//    change no number) and without `conditions` and `sweep` (they become the conditions'
//    own fingerprints, so that adding a condition or a grid point leaves the others valid);
//  - the bytes of every file the case read (core/input_files.hpp): .avl and AFILE files,
//    NASTRAN bulk data, OP4, CSV and HDF5 structure files, correction files;
//  - per condition: the case's fingerprint and every resolved value of the condition (Mach,
//    angles, rates, controls, air data as resolved from altitude or speed, trim, mass, c.g.),
//    its name and line excluded.
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "flexstab/config/case_input.hpp"

namespace flexstab::config {

/// The case's part. `files` as read (their contents are read again here and hashed);
/// InputError naming a file that can no longer be read.
std::string case_fingerprint(const YAML::Node& root, const std::vector<std::string>& files);

/// One condition's fingerprint on top of its case's.
std::string condition_fingerprint(const std::string& case_fingerprint, const ConditionInput& ci);

/// The YAML tree as one canonical text: mappings with keys sorted, every scalar with its
/// length, so that formatting, comments, key order and line numbers do not count but every
/// value does (exposed for the tests).
std::string canonical_yaml(const YAML::Node& node);

}  // namespace flexstab::config
