# The solvers (compactTablet, spinUpFlow, dissolveTablet) arrive with their issues.
