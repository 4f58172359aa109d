# bad spec: a list instead of a mapping
- name: arm
- joints: []
