# expect: the file is empty
# schema: rejects
