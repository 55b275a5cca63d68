# dem/core: particle arrays, snapshot records, vectors (headers only).
