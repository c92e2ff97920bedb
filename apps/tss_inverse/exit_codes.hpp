#pragma once
// The command's exit codes, shared by its subcommands (docs/maneuver-format.md): 3 is the subcommand's own
// failure (the inverse method's for a run, no boundary found for `mte --min-time`).
namespace tss::app {
enum ExitCode { kOk = 0, kUsage = 1, kInvalidInput = 2, kInverseFailed = 3, kNoBoundary = 3 };
}  // namespace tss::app
