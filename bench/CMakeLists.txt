# bench: filled in next
