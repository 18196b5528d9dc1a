resolution: 0.01
origin: [1.5, -2.0]
dxf_units: cm
layers:
  default: ignore
  map:
    - {name: Walls, class: wall}
    - {name: "010 Aussenwände", class: exterior}
georeference: {latitude_deg: 47.2, longitude_deg: 9.5, height_m: 450.0, heading_deg: 12.0}
