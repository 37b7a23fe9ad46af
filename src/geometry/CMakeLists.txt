# owned by the geometry work
