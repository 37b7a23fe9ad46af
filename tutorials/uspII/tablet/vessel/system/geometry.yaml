# USP <711> Apparatus 2 with the seed's 1 L fill (its Table 2.1); every dimension not given is
# the default in $TABLETSIM_DIR/etc/geometry.yaml.
format: 1
vessel:
  diameter: 0.100
  fillVolume: 1.0e-3
paddle:
  bladeClearance: 0.025
