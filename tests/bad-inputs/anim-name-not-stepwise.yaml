animation: {duration: 2}
model: {specular: {keys: [[0, phong], [1, blinn]]}}
