#pragma once
// `tss_inverse kinds`: the built-in maneuver kinds of the registry, their parameters with
// units, defaults and ranges (--markdown: the table docs/maneuver-format.md shows).
namespace tss::app {
int kinds_command(int argc, char** argv);
}
