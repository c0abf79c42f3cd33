name: broken
robot: {at: kitchen}
places:
  - {name: kitchen, type: room}
objects:
  - {type: mug, in: kitchen}
