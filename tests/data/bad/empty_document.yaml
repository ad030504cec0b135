# expect: got an empty document
# (nothing but comments)
