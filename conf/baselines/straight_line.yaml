# The segment from start to goal; the floor of every table.
name: straight_line
type: straight_line
label: straight line
