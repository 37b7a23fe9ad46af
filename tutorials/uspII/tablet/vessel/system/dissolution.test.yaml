format: 1
particles:
  source: tablet
  tablet:
    case: ../../compaction/test   # pureApi -test's 200-particle tablet
