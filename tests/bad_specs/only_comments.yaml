# bad spec: nothing but comments
# name: arm
