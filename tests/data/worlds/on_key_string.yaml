# `on:` and `off`/`yes` values must stay strings under YAML 1.2
name: yes
robot: {at: kitchen}
places:
  - {name: kitchen, type: room}
  - {name: table, type: table, in: kitchen, surface: true}
objects:
  - {name: mug, type: mug, on: table}
  - {name: lamp, type: lamp, in: kitchen, switchable: true, powered: false}
