# expect: :4:1: a tab in the indentation; YAML indents with spaces only
# schema: rejects
plant:
	type: cart_pole
