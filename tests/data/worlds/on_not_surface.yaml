name: broken
robot: {at: kitchen}
places:
  - {name: kitchen, type: room}
  - {name: fridge, type: fridge, in: kitchen, container: true, openable: true, open: false}
objects:
  - {name: milk, type: milk, on: fridge}
