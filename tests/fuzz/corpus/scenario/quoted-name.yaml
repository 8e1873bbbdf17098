name: "a\"b\\c\n"
description: |
  two
  lines
