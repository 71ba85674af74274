# BARN world 12 (Perille et al. 2020) from ../shared/benchmarks/barn or $OMNI_NAV_BARN_DIR:
# static map = the side walls, every other obstacle unmapped (sim/barn.py).
barn: 12
