objects: [{type: mesh, file: nowhere.obj}]
