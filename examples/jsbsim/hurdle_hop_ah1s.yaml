# The paper's hurdle-hop (Sec. IV: 40 m over 20 s at 30 m/s, zero sideslip, the paper's steps)
# on JSBSim's AH-1S, the family of the paper's AH-1G. Needs the optional JSBSim adapter
# (scripts/setup --jsbsim; docs/jsbsim.md). The AH-1S's trim tables put 60 kt near 1000 ft,
# where R_D = 0 is; the hop flies at 100 m above that.
name: hurdle-hop on the AH-1S
model:
  builtin: "jsbsim:ah1s"
trajectory:
  kind: hurdle_hop
  duration: 30
constraint:
  sideslip_deg: 0
solver:
  method: tss
  slow_step: 0.25
  fast_intervals: 4
  integration_step: 0.03125
  drift_correction: true
