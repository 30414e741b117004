name: a
robot: r.xml
duration: 1
controllers: &a [*a]
