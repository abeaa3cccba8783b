# agri_machine_stack fitted response model (agri doe fit --export)
response: Y2
coded: true
factors:
  - name: X1
    low: 0.9
    high: 1.5
    region: [0.9, 1.5]
  - name: X2
    low: 180
    high: 300
    region: [180, 300]
  - name: X3
    low: 5
    high: 15
    region: [5, 15]
terms:
  intercept: 8.962
  X1: 0.5975
  X2: -0.3275
  X3: 0.29
  X1*X2: 0.6125
  X1*X3: 0.4475
  X1^2: 0.83525
  X2^2: 0.45025
  X3^2: 0.38025
response_range: [8.52, 11.65]
r2: 0.939712057459
r2_adj: 0.879424114918
r2_pred: 0.746800918307
