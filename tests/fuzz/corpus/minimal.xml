<genome version="1"><lrf orientation="0" range="0" threshold="0"/><horizontal><pi/></horizontal><vertical><adf/></vertical></genome>
