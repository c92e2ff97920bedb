#pragma once
// `tss_inverse analyze MODEL_OR_MANEUVER [--speed V] [--heading] [--json]`: trim, poles and
// transmission zeros of the model linearised at trim.
namespace tss::app {
int analyze_command(int argc, char** argv);
}
