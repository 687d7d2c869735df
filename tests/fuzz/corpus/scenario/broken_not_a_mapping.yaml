# expect: the top level: expected a mapping, got a list
# schema: rejects
- plant
- cost
