# The office floor as the robot believes it, where the belief is wrong: the stapler has gone
# (actually: none), the report is in the supply cupboard rather than on the printer tray and
# the milk is not in the office fridge. Only the simulation reads `actually` (docs/worlds.md).
name: office_missing
robot: {at: reception}

people:
  - {name: user, at: open_space}
  - {name: maria, at: office_a, synonyms: [boss]}
  - {name: li, at: office_b}
  - {name: sam, at: meeting_table}

places:
  - {name: reception, type: room, synonyms: [lobby, entrance]}
  - {name: open_space, type: room, synonyms: [open space, open plan, work area]}
  - {name: office_a, type: room, synonyms: [maria's office, office a]}
  - {name: office_b, type: room, synonyms: [li's office, office b]}
  - {name: meeting_room, type: room, synonyms: [meeting room, conference room]}
  - {name: kitchenette, type: room, synonyms: [office kitchen, break room]}
  - {name: print_room, type: room, synonyms: [print room, copy room]}
  - {name: reception_desk, type: desk, in: reception, surface: true, synonyms: [front desk]}
  - {name: user_desk, type: desk, in: open_space, surface: true, synonyms: [my desk]}
  - {name: shared_desk, type: desk, in: open_space, surface: true, synonyms: [hot desk]}
  - {name: filing_cabinet, type: cabinet, in: open_space, container: true, openable: true, open: false, synonyms: [file cabinet]}
  - {name: maria_desk, type: desk, in: office_a, surface: true}
  - {name: li_desk, type: desk, in: office_b, surface: true}
  - {name: li_drawer, type: drawer, in: office_b, container: true, openable: true, open: false}
  - {name: meeting_table, type: table, in: meeting_room, surface: true, synonyms: [conference table]}
  - {name: whiteboard_shelf, type: shelf, in: meeting_room, surface: true}
  - {name: kitchen_counter, type: counter, in: kitchenette, surface: true}
  - {name: office_fridge, type: fridge, in: kitchenette, container: true, openable: true, open: false, synonyms: [refrigerator]}
  - {name: supply_cupboard, type: cupboard, in: print_room, container: true, openable: true, open: false, synonyms: [supply cabinet, stationery cupboard]}
  - {name: printer_tray, type: tray, in: print_room, surface: true, synonyms: [output tray]}

objects:
  - {name: stapler, type: stapler, on: shared_desk, actually: none}
  - {name: report, type: report, on: printer_tray, synonyms: [printout, document], actually: {in: supply_cupboard}}
  - {name: folder, type: folder, in: filing_cabinet, synonyms: [file]}
  - {name: laptop, type: laptop, on: user_desk, synonyms: [computer]}
  - {name: charger, type: charger, on: li_desk, synonyms: [power adapter]}
  - {name: mug, type: mug, on: kitchen_counter, synonyms: [cup]}
  - {name: milk, type: milk, in: office_fridge, actually: none}
  - {name: lunchbox, type: lunchbox, in: office_fridge, synonyms: [lunch]}
  - {name: marker, type: marker, on: whiteboard_shelf, synonyms: [pen]}
  - {name: notebook, type: notebook, on: meeting_table, synonyms: [notepad]}
  - {name: paper, type: paper, in: supply_cupboard, synonyms: [printer paper]}
  - {name: keycard, type: keycard, in: li_drawer, synonyms: [badge, access card]}
  - {name: parcel, type: parcel, on: reception_desk, synonyms: [package]}
  - {name: printer, type: printer, in: print_room, switchable: true, powered: false}
  - {name: coffee_machine, type: coffee_machine, on: kitchen_counter, switchable: true, powered: false, synonyms: [coffee machine, coffee maker]}
  - {name: projector, type: projector, in: meeting_room, switchable: true, powered: false, synonyms: [beamer]}
  - {name: office_light, type: light, in: office_a, switchable: true, powered: true, synonyms: [lights]}
