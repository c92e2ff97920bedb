trajectory:
  kind: table
  file: path.csv
