# The apartment of worlds/apartment.yaml with a drinking glass on the counter, for the household pack.
# World file format: docs/worlds.md. Read with a YAML 1.2 loader, so `on:` is the string "on".
name: household_apartment
robot: {at: living_room}

people:
  - {name: user, at: living_room}
  - {name: anna, at: kitchen}
  - {name: tom, at: bedroom}
  - {name: grandma, at: sofa, synonyms: [granny, grandmother]}

places:
  # rooms
  - {name: kitchen, type: room}
  - {name: living_room, type: room, synonyms: [living room, lounge]}
  - {name: bedroom, type: room}
  - {name: bathroom, type: room}
  - {name: hallway, type: room, synonyms: [hall, corridor]}
  # kitchen
  - {name: kitchen_table, type: table, in: kitchen, surface: true}
  - {name: counter, type: counter, in: kitchen, surface: true, synonyms: [kitchen counter, worktop]}
  - {name: fridge, type: fridge, in: kitchen, container: true, openable: true, open: false, synonyms: [refrigerator]}
  - {name: cupboard, type: cupboard, in: kitchen, container: true, openable: true, open: false}
  - {name: kitchen_drawer, type: drawer, in: kitchen, container: true, openable: true, open: false}
  # living room
  - {name: coffee_table, type: table, in: living_room, surface: true}
  - {name: sofa, type: sofa, in: living_room, surface: true, synonyms: [couch]}
  - {name: bookshelf, type: shelf, in: living_room, surface: true, synonyms: [bookcase]}
  # bedroom
  - {name: desk, type: desk, in: bedroom, surface: true}
  - {name: bedside_table, type: table, in: bedroom, surface: true, synonyms: [nightstand]}
  - {name: wardrobe, type: wardrobe, in: bedroom, container: true, openable: true, open: false, synonyms: [closet]}
  - {name: bedroom_drawer, type: drawer, in: bedroom, container: true, openable: true, open: false}
  # bathroom
  - {name: bathroom_shelf, type: shelf, in: bathroom, surface: true}
  - {name: cabinet, type: cabinet, in: bathroom, container: true, openable: true, open: false, synonyms: [medicine cabinet]}
  # hallway
  - {name: shoe_rack, type: rack, in: hallway, surface: true, synonyms: [shoe rack]}
  - {name: front_door, type: door, in: hallway, openable: true, open: false}

objects:
  - {name: mug, type: mug, on: kitchen_table, synonyms: [cup]}
  - {name: red_mug, type: mug, on: desk, states: [red], synonyms: [red cup]}
  - {name: pen, type: pen, on: desk}
  - {name: notebook, type: notebook, on: desk}
  - {name: book, type: book, on: bookshelf}
  - {name: remote, type: remote, on: coffee_table, synonyms: [remote control, controller]}
  - {name: phone, type: phone, on: sofa, synonyms: [mobile, cellphone]}
  - {name: keys, type: keys, on: shoe_rack, synonyms: [key]}
  - {name: milk, type: milk, in: fridge}
  - {name: juice, type: juice, in: fridge}
  - {name: water_bottle, type: bottle, on: counter, synonyms: [water, water bottle]}
  - {name: apple, type: apple, on: counter, synonyms: [fruit]}
  - {name: glass, type: glass, on: counter, synonyms: [drinking glass, tumbler, tumbler glass]}
  - {name: coffee, type: coffee, on: counter, states: [hot]}
  - {name: glasses, type: glasses, on: bedside_table, synonyms: [spectacles, eyeglasses]}
  - {name: towel, type: towel, on: bathroom_shelf}
  - {name: medicine, type: medicine, in: cabinet, synonyms: [pills, tablets]}
  - {name: laptop, type: laptop, on: desk, synonyms: [computer]}
  # appliances
  - {name: tv, type: tv, in: living_room, switchable: true, powered: false, synonyms: [television, telly]}
  - {name: lamp, type: lamp, in: bedroom, switchable: true, powered: true}
  - {name: kettle, type: kettle, on: counter, switchable: true, powered: false}
  - {name: radio, type: radio, in: kitchen, switchable: true, powered: false}
  - {name: fan, type: fan, in: bedroom, switchable: true, powered: false}
  - {name: light, type: light, in: hallway, switchable: true, powered: false, synonyms: [hallway light, hall light]}
