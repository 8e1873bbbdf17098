# The paper's eq. (11) read literally (docs/controller.md switching_form: literal):
# u_sw = M(−λ1 sig(s)^½ − λ2 w), ẇ = sign(s), with λ2 = χ + ε²/4 + λ1 ε/4 multiplying the
# whole integral — unlike the default integral form ż = −λ2 sign(s) that the paper's proof
# (eq. 15) needs. Everything else is the `paper` preset (adaptation paper, μ = 0,
# coupling attitude), so λ1 still grows without bound and the run is expected to DIVERGE:
# exit 3, with the outputs written up to the failing sample (docs/cascade-finding.md).
#   quadtwist run scenarios/paper-literal-switching.yaml --out results/paper-literal
name: paper-literal-switching
controller:
  type: astsmc
  switching_form: literal
