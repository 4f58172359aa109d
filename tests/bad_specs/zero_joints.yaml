# bad spec: an empty joint list
name: arm
joints: []
