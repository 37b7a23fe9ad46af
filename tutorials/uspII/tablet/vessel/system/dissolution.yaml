# The tablet of ../compaction (tutorials/compaction/pureApi: 1200 particles of sodium carbonate
# pressed in a 10 mm die, bonded) set down flat on the vessel bottom under the paddle, settled
# without flow, then released into the developed flow (docs/validation.md, "The compacted tablet
# in the vessel").
format: 1
particles:
  source: tablet
  tablet:
    case: ../compaction
