a: &a [1, 2]
b: &b [*a, *a, *a]
c: [*b, *b, *b]
