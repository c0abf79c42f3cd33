name: broken
robot: {at: kitchen}
places:
  - {name: kitchen, type: room}
  - {name: table, type: table, in: kitchen, surface: true}
objects:
  - {name: mug, type: mug, in: table}
