# bad spec: a plain value instead of a mapping
just some text
