name: broken
places: [ {name: kitchen, type: room
