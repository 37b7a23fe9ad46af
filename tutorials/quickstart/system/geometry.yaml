# USP <711> Apparatus 2 with a 900 mL fill; every dimension not given is the default in
# $TABLETSIM_DIR/etc/geometry.yaml.
format: 1
vessel:
  diameter: 0.100
  fillVolume: 9.0e-4
paddle:
  bladeClearance: 0.025
