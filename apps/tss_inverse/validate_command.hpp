#pragma once
// `tss_inverse validate`: a nonlinear model beside Padfield's published Helisim tables
// (derivatives and modes at every tabulated speed) and the Bo-105 flight-test trim, as
// Markdown tables (the docs' validation section is this output).
namespace tss::app {
int validate_command(int argc, char** argv);
}
