# agri_machine_stack fitted response model (agri doe fit --export)
response: Y1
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
  intercept: 79.52
  X1: -4.6
  X2: 2.5375
  X3: -1.9875
  X1*X2: 3.85
  X2*X3: -5.775
  X1^2: -4.4975
  X2^2: -3.7225
  X3^2: -3.7725
response_range: [60.2, 82.2]
r2: 0.949809285617
r2_adj: 0.899618571234
r2_pred: 0.792121945827
