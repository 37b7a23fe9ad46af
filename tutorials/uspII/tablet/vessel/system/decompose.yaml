format: 1
numberOfRanks: 1
