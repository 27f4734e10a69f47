# Skeleton quality benchmark (see README).
