#pragma once
// Checks every subcommand makes before it computes anything: no output may be one of its
// inputs (`pilco rollout s.yaml --out s.yaml` would replace the scenario by a trajectory),
// and every output must be writable, so that a long computation is not lost at the end to a
// missing folder or a typo.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pilco::app {

/// A path given on the command line and what it is ("--data", "SCENARIO").
struct NamedPath {
  std::string what;
  std::filesystem::path path;
};

/// Throws InvalidArgument "--out t.csv is the --data input t.csv; choose another output" when
/// `output` names the same file as one of `inputs` (through any relative path or link).
void refuseOutputThatIsAnInput(const NamedPath& output, const std::vector<NamedPath>& inputs);

/// For an output folder: throws InvalidArgument when an input lies in `folder` under a name
/// the command writes there (`writes(file name)` is true).
void refuseInputsInOutputFolder(const NamedPath& folder, const std::vector<NamedPath>& inputs,
                                const std::function<bool(const std::string&)>& writes);

/// Throws IoError unless a file can be written at `output`: its folder exists and is writable,
/// and it is not itself a folder.
void requireWritableFile(const NamedPath& output);

/// Throws IoError unless `folder` is a writable folder or can be created (its nearest existing
/// ancestor is a writable folder).
void requireWritableFolder(const NamedPath& folder);

}  // namespace pilco::app
